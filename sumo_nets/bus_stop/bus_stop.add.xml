<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <!-- the bus stop of line 1, in the bus bay of the north arm (lane 1 of n_out1), 30 to 50 m
         after the junction, beside the general lane the ego drives -->
    <busStop id="stop_north" lane="n_out1_1" startPos="30.0" endPos="50.0" lines="1"/>
</additional>
