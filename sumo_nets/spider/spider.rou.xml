<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic on the netgenerate spider web, driven and routed by SUMO (flows with a
     departure probability per second, drawn from SUMO's seed): cars through the lights of the
     centre A1 and around the inner ring, bicycles on the inner ring and persons on the sidewalks
     and crossings of the centre.  The ego (added by the package) drives the route "ego": in along
     arm 1 (from the east), left onto the inner ring at B1, right at B2 into arm 2, right at the
     lights of A1 and out along arm 3 (to the west). -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" sigma="0.5"/>
    <vType id="bike" vClass="bicycle" length="1.8" width="0.65"/>
    <vType id="ped" vClass="pedestrian" width="0.6" length="0.4"/>

    <route id="ego" edges="C1B1 B1B2 B2A1 A1B3 B3C3"/>

    <flow id="arm4_north" type="car" from="C4B4" to="B2C2" begin="0" end="3600" probability="0.04"/>
    <flow id="arm3_east" type="car" from="C3B3" to="B1C1" begin="0" end="3600" probability="0.04"/>
    <flow id="arm2_south" type="car" from="C2B2" to="B4C4" begin="0" end="3600" probability="0.03"/>
    <flow id="arm1_west" type="car" from="C1B1" to="B3C3" begin="0" end="3600" probability="0.03"/>
    <flow id="ring_ccw" type="car" from="B4B1" to="B2B3" begin="0" end="3600" probability="0.03"/>
    <flow id="ring_cw" type="car" from="B3B2" to="B1B4" begin="0" end="3600" probability="0.03"/>
    <flow id="ring_bikes" type="bike" from="C1B1" to="B2C2" begin="0" end="3600" probability="0.02"/>
    <personFlow id="walk_arm3" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="A1B2" to="A1B4"/>
    </personFlow>
    <personFlow id="walk_arm2" type="ped" begin="0" end="3600" probability="0.03">
        <walk from="B3A1" to="A1B1"/>
    </personFlow>
</routes>
