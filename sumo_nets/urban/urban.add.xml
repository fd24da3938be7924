<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <!-- a kerbside bus stop in the eastbound right lane, x 297-312 m, just before the mid-block crossing -->
    <busStop id="stop_east" lane="j1_m_1" startPos="140.0" endPos="155.0"/>
    <busStop id="stop_west" lane="j2_m_1" startPos="60.0" endPos="75.0"/>
</additional>
