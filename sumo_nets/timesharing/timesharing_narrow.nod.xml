<?xml version="1.0" encoding="UTF-8"?>
<!-- Scenario 2: a straight single lane, 2.5 m wide, long enough for 30 s at 12 m/s. -->
<nodes>
    <node id="w" x="-50.0" y="0.0" type="priority"/>
    <node id="e" x="1000.0" y="0.0" type="priority"/>
</nodes>
