<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic driven by SUMO's own models, free to meet the ego (added by the package),
     which drives the eastbound left lane; the bus line stops in the eastbound right lane.
     Eastbound cars use both lanes (they pass the ego and change lanes around it and the bus), cars
     from the south side street at j1 turn into the eastbound carriageway ahead of or behind the
     ego, side-street cars cross the main street at j2 or turn left across it into the ego's
     carriageway, and pedestrians cross the side streets at j2. -->
<routes>
    <vType id="ego" vClass="passenger" length="5.0" width="2.0" minGap="0.0" guiShape="passenger"/>
    <vType id="parked" vClass="passenger" length="5.0" width="2.0" minGap="0.0"/>
    <vType id="car" vClass="passenger" length="4.5" width="1.8" maxSpeed="13.9" sigma="0.5"/>
    <vType id="bus" vClass="bus" length="12.0" width="2.5" maxSpeed="11.0" guiShape="bus"/>
    <vType id="walker" vClass="pedestrian" speed="1.4" width="0.6" length="0.6"/>

    <route id="east" edges="w_j1 j1_m m_j2 j2_e"/>
    <route id="west" edges="e_j2 j2_m m_j1 j1_w"/>
    <route id="north2_west" edges="n2_j2 j2_m m_j1 j1_w"/>
    <route id="north1_west" edges="n1_j1 j1_w"/>
    <route id="east_at_stop" edges="j1_m m_j2 j2_e"/>
    <route id="south1_east" edges="s1_j1 j1_m m_j2 j2_e"/>
    <route id="south2_north" edges="s2_j2 j2_n2"/>
    <route id="north2_south" edges="n2_j2 j2_s2"/>
    <route id="north2_east" edges="n2_j2 j2_e"/>
    <route id="west_at_kerb" edges="j2_m m_j1 j1_w"/>

    <!-- the bus that is at the stop when the ego arrives, and the line behind it -->
    <vehicle id="bus0" type="bus" route="east_at_stop" depart="0" departLane="1" departPos="120.0">
        <stop busStop="stop_east" duration="90"/>
    </vehicle>
    <!-- parked cars on the westbound side -->
    <vehicle id="parked_w0" type="car" route="west_at_kerb" depart="0" departLane="1" departPos="20.0" departSpeed="0">
        <stop lane="j2_m_1" startPos="15.0" endPos="20.0" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_w1" type="car" route="west_at_kerb" depart="0" departLane="1" departPos="30.0" departSpeed="0">
        <stop lane="j2_m_1" startPos="25.0" endPos="30.0" parking="true" duration="100000"/>
    </vehicle>

    <flow id="westbound" type="car" route="west" begin="0" end="300" period="5" departLane="random" departSpeed="max"/>
    <flow id="eastbound" type="car" route="east" begin="0" end="300" period="9" departLane="random" departSpeed="max"/>
    <flow id="from_north2" type="car" route="north2_west" begin="0" end="300" period="15" departSpeed="max"/>
    <flow id="from_north1" type="car" route="north1_west" begin="0" end="300" period="15" departSpeed="max"/>

    <personFlow id="walkers_s2" begin="0" end="300" period="12">
        <walk from="s2_j2" to="j2_n2"/>
    </personFlow>
    <personFlow id="walkers_n2" begin="5" end="300" period="17">
        <walk from="n2_j2" to="j2_s2"/>
    </personFlow>
    <!-- across the ego's path and into its carriageway -->
    <flow id="from_south1_east" type="car" route="south1_east" begin="6" end="300" period="20" departSpeed="max"/>
    <flow id="from_south2_north" type="car" route="south2_north" begin="7" end="300" period="10" departSpeed="max"/>
    <flow id="from_north2_south" type="car" route="north2_south" begin="9" end="300" period="10" departSpeed="max"/>
    <flow id="from_north2_east" type="car" route="north2_east" begin="14" end="300" period="15" departSpeed="max"/>
    <!-- the bus line behind the first bus -->
    <flow id="busline" type="bus" route="east" begin="20" end="300" period="120" departLane="1">
        <stop busStop="stop_east" duration="20"/>
    </flow>
</routes>
