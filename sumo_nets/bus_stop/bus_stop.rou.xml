<?xml version="1.0" encoding="UTF-8"?>
<!-- Traffic at the hand-written junction, driven and routed by SUMO (flows with a departure
     probability per second, drawn from SUMO's seed; the bus line every 45 s from t = 30 s): bus line 1 from the
     south, straight through the lights into the bus bay, 40 s at the stop, then merging into the
     north arm's lane; cars on every arm (oncoming to the ego's left turn, behind it, and turning
     into the north arm beside the bus bay), bicycles and persons on the sidewalks and crossings.
     The ego (added by the package) drives the route "ego": in from the west, left at the lights
     of J, past the bus stop and out to the north. -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" sigma="0.5"/>
    <vType id="bus" vClass="bus" length="12.0" width="2.5" sigma="0.5"/>
    <vType id="bike" vClass="bicycle" length="1.8" width="0.65"/>
    <vType id="ped" vClass="pedestrian" width="0.6" length="0.4"/>

    <route id="ego" edges="w_in0 w_in1 n_out1 n_out2"/>

    <flow id="bus_line1" type="bus" line="1" from="s_in" to="n_out2" begin="30" end="3600" period="45">
        <stop busStop="stop_north" duration="40"/>
    </flow>
    <flow id="oncoming" type="car" from="e_in" to="w_out0" begin="0" end="3600" probability="0.04"/>
    <flow id="west_straight" type="car" from="w_in0" to="e_out" begin="0" end="3600" probability="0.02"/>
    <flow id="south_north" type="car" from="s_in" to="n_out2" begin="0" end="3600" probability="0.03"/>
    <flow id="north_south" type="car" from="n_in2" to="s_out" begin="0" end="3600" probability="0.04"/>
    <flow id="east_north" type="car" from="e_in" to="n_out2" begin="0" end="3600" probability="0.02"/>
    <flow id="south_bikes" type="bike" from="s_in" to="w_out0" begin="0" end="3600" probability="0.01"/>
    <personFlow id="walk_west_north" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="w_in1" to="n_out1"/>
    </personFlow>
    <personFlow id="walk_to_the_stop" type="ped" begin="0" end="3600" probability="0.02">
        <walk from="e_out" busStop="stop_north"/>
    </personFlow>
</routes>
