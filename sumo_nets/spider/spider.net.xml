<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T12:57:36.499106+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <spider_network>
        <spider value="true"/>
        <spider.arm-number value="4"/>
        <spider.circle-number value="2"/>
        <spider.space-radius value="60"/>
    </spider_network>

    <output>
        <output-file value="spider.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.lanewidth value="3.2"/>
        <default.sidewalk-width value="2.0"/>
    </building_defaults>

    <tls_building>
        <tls.set value="A1"/>
        <tls.cycle.time value="50"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-120.00,-120.00,120.00,120.00" origBoundary="-120.00,-120.00,120.00,120.00" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-1.60,7.20 -1.95,4.75 -3.00,3.00 -3.20,2.88"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-1.60,7.20 -1.60,-7.20"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-1.60,7.20 -1.05,3.35 -0.96,3.20"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-3.20,2.88 -4.75,1.95 -7.20,1.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-0.96,3.20 0.60,0.60 3.35,-1.05 7.20,-1.60"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="7.20,1.60 4.75,1.95 3.00,3.00 2.88,3.20"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="7.20,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="7.20,1.60 3.35,1.05 3.20,0.96"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="2.88,3.20 1.95,4.75 1.60,7.20"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="3.20,0.96 0.60,-0.60 -1.05,-3.35 -1.60,-7.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="1.60,-7.20 1.95,-4.75 3.00,-3.00 3.20,-2.88"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="1.60,-7.20 1.60,7.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="1.60,-7.20 1.05,-3.35 0.96,-3.20"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="3.20,-2.88 4.75,-1.95 7.20,-1.60"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="0.96,-3.20 -0.60,-0.60 -3.35,1.05 -7.20,1.60"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-7.20,-1.60 -4.75,-1.95 -3.00,-3.00 -2.88,-3.20"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-7.20,-1.60 7.20,-1.60"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-7.20,-1.60 -3.35,-1.05 -3.20,-0.96"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-2.88,-3.20 -1.95,-4.75 -1.60,-7.20"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-3.20,-0.96 -0.60,0.60 1.05,3.35 1.60,7.20"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1B2 B2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,5.20 -3.20,5.20" outlineShape="3.20,7.20 -3.20,7.20 -7.20,3.20 -7.20,5.20 -5.20,7.20 -3.20,7.20 -7.20,3.20 7.20,3.20 5.98,3.31 4.98,3.64 4.20,4.20 3.64,4.98 3.31,5.98"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.20,-3.20 5.20,3.20" outlineShape="7.20,-3.20 7.20,3.20 3.20,7.20 5.20,7.20 7.20,5.20 7.20,3.20 3.20,7.20 3.20,-7.20 3.31,-5.98 3.64,-4.98 4.20,-4.20 4.98,-3.64 5.98,-3.31"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1B4 B4A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-5.20 3.20,-5.20" outlineShape="-3.20,-7.20 3.20,-7.20 7.20,-3.20 7.20,-5.20 5.20,-7.20 3.20,-7.20 7.20,-3.20 -7.20,-3.20 -5.98,-3.31 -4.98,-3.64 -4.20,-4.20 -3.64,-4.98 -3.31,-5.98"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1B3 B3A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-5.20,3.20 -5.20,-3.20" outlineShape="-7.20,3.20 -7.20,-3.20 -3.20,-7.20 -5.20,-7.20 -7.20,-5.20 -7.20,-3.20 -3.20,-7.20 -3.20,7.20 -3.31,5.98 -3.64,4.98 -4.20,4.20 -4.98,3.64 -5.98,3.31"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-7.20,3.20 -7.20,5.20 -5.20,7.20 -3.20,7.20 -3.31,5.98 -3.64,4.98 -4.20,4.20 -4.98,3.64 -5.98,3.31"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,7.20 5.20,7.20 7.20,5.20 7.20,3.20 5.98,3.31 4.98,3.64 4.20,4.20 3.64,4.98 3.31,5.98"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,-3.20 7.20,-5.20 5.20,-7.20 3.20,-7.20 3.31,-5.98 3.64,-4.98 4.20,-4.20 4.98,-3.64 5.98,-3.31"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-3.20,-7.20 -5.20,-7.20 -7.20,-5.20 -7.20,-3.20 -5.98,-3.31 -4.98,-3.64 -4.20,-4.20 -3.64,-4.98 -3.31,-5.98"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="13.43" length="12.75" width="3.20" shape="64.15,1.60 62.01,2.21 59.08,4.06 55.36,7.13 53.74,8.66"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="64.15,1.60 45.45,1.60"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="13.89" length="2.86" width="3.20" shape="64.15,1.60 61.37,0.93"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="13.43" length="4.00" width="3.20" shape="53.74,8.66 50.84,11.42"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="13.89" length="16.36" width="3.20" shape="61.37,0.93 57.85,-1.09 53.59,-4.45 48.58,-9.16"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="13.43" length="16.75" width="3.20" shape="50.84,-11.42 55.36,-7.13 59.08,-4.06 62.01,-2.21 64.15,-1.60"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="50.84,-11.42 55.12,-5.71 56.55,0.00 55.12,5.71 50.84,11.42"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="50.84,-11.42 55.39,-5.73 56.00,-1.66 52.69,0.79 45.45,1.60"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="45.45,-1.60 46.83,-1.76"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="45.45,-1.60 64.15,-1.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="8.02" length="6.32" width="3.20" shape="45.45,-1.60 51.73,-0.89"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="46.83,-1.76 49.65,-2.07 51.57,-3.49 51.22,-5.85 48.58,-9.16"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="8.02" length="16.49" width="3.20" shape="51.73,-0.89 52.69,-0.79 56.00,1.66 55.39,5.73 50.84,11.42"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="48.58,9.16 51.22,5.85 51.57,3.49 49.65,2.07 45.45,1.60"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="9.60" length="20.89" width="3.20" shape="48.58,9.16 52.01,4.58 53.16,0.00 52.01,-4.58 48.58,-9.16"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.22" width="3.20" shape="48.58,9.16 53.59,4.45 57.85,1.09 61.37,-0.93 64.15,-1.60"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="62.15,-3.20 62.15,3.20" outlineShape="64.15,-3.20 64.15,3.30 64.15,3.20 63.03,3.46 61.54,4.24 60.15,5.22 60.15,-5.22 61.54,-4.24 63.03,-3.46"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1B4 B4B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="48.86,-6.61 53.39,-11.14" outlineShape="47.45,-8.03 51.97,-12.55 52.04,-12.62 54.84,-9.76 50.27,-5.20 48.80,-3.84 49.36,-4.41 49.37,-5.35 48.73,-6.55"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="47.45,3.20 47.45,-3.20" outlineShape="45.45,3.20 45.45,-3.20 47.40,-3.33 48.70,-3.74 49.36,-4.41 49.37,-5.20 49.45,-3.20 49.45,3.20 49.37,5.20 49.36,4.41 48.70,3.74 47.40,3.33"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="53.39,11.14 48.86,6.61" outlineShape="51.97,12.55 47.45,8.03 47.38,7.96 47.45,8.03 48.73,6.55 49.37,5.35 49.36,4.41 48.80,3.84 50.27,5.20 54.80,9.73"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="51.97,12.55 53.39,13.97 64.15,5.20 64.15,3.20 63.03,3.46 61.54,4.24 59.69,5.54 57.48,7.36 54.91,9.70"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="64.15,-3.20 64.15,-5.20 53.39,-13.97 51.97,-12.55 54.91,-9.70 57.48,-7.36 59.69,-5.54 61.54,-4.24 63.03,-3.46"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="47.45,-8.03 46.03,-6.61 45.45,-5.20 45.45,-3.20 47.40,-3.33 48.70,-3.74 49.36,-4.41 49.37,-5.35 48.73,-6.55"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="45.45,3.20 45.45,5.20 46.03,6.61 47.45,8.03 48.73,6.55 49.37,5.35 49.36,4.41 48.70,3.74 47.40,3.33"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="13.43" length="12.75" width="3.20" shape="-1.60,64.15 -2.21,62.01 -4.06,59.08 -7.13,55.36 -8.66,53.74"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="-1.60,64.15 -1.60,45.45"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="13.89" length="2.86" width="3.20" shape="-1.60,64.15 -0.93,61.37"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="13.43" length="4.00" width="3.20" shape="-8.66,53.74 -11.42,50.84"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="13.89" length="16.36" width="3.20" shape="-0.93,61.37 1.09,57.85 4.45,53.59 9.16,48.58"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="13.43" length="16.75" width="3.20" shape="11.42,50.84 7.13,55.36 4.06,59.08 2.21,62.01 1.60,64.15"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="11.42,50.84 5.71,55.12 -0.00,56.55 -5.71,55.12 -11.42,50.84"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="11.42,50.84 5.73,55.39 1.66,56.00 -0.79,52.69 -1.60,45.45"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="1.60,45.45 1.76,46.83"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="1.60,45.45 1.60,64.15"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="8.02" length="6.32" width="3.20" shape="1.60,45.45 0.89,51.73"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="1.76,46.83 2.07,49.65 3.49,51.57 5.85,51.22 9.16,48.58"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="8.02" length="16.49" width="3.20" shape="0.89,51.73 0.79,52.69 -1.66,56.00 -5.73,55.39 -11.42,50.84"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="-9.16,48.58 -5.85,51.22 -3.49,51.57 -2.07,49.65 -1.60,45.45"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="9.60" length="20.89" width="3.20" shape="-9.16,48.58 -4.58,52.01 -0.00,53.16 4.58,52.01 9.16,48.58"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.22" width="3.20" shape="-9.16,48.58 -4.45,53.59 -1.09,57.85 0.93,61.37 1.60,64.15"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,62.15 -3.20,62.15" outlineShape="3.20,64.15 -3.30,64.15 -3.20,64.15 -3.46,63.03 -4.24,61.54 -5.22,60.15 5.22,60.15 4.24,61.54 3.46,63.03"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="6.61,48.86 11.14,53.39" outlineShape="8.03,47.45 12.55,51.97 12.62,52.04 9.76,54.84 5.20,50.27 3.84,48.80 4.41,49.36 5.35,49.37 6.55,48.73"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A1 A1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,47.45 3.20,47.45" outlineShape="-3.20,45.45 3.20,45.45 3.33,47.40 3.74,48.70 4.41,49.36 5.20,49.37 3.20,49.45 -3.20,49.45 -5.20,49.37 -4.41,49.36 -3.74,48.70 -3.33,47.40"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-11.14,53.39 -6.61,48.86" outlineShape="-12.55,51.97 -8.03,47.45 -7.96,47.38 -8.03,47.45 -6.55,48.73 -5.35,49.37 -4.41,49.36 -3.84,48.80 -5.20,50.27 -9.73,54.80"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="-12.55,51.97 -13.97,53.39 -5.20,64.15 -3.20,64.15 -3.46,63.03 -4.24,61.54 -5.54,59.69 -7.36,57.48 -9.70,54.91"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="3.20,64.15 5.20,64.15 13.97,53.39 12.55,51.97 9.70,54.91 7.36,57.48 5.54,59.69 4.24,61.54 3.46,63.03"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="8.03,47.45 6.61,46.03 5.20,45.45 3.20,45.45 3.33,47.40 3.74,48.70 4.41,49.36 5.35,49.37 6.55,48.73"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-3.20,45.45 -5.20,45.45 -6.61,46.03 -8.03,47.45 -6.55,48.73 -5.35,49.37 -4.41,49.36 -3.74,48.70 -3.33,47.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="13.43" length="16.75" width="3.20" shape="-50.84,11.42 -55.36,7.13 -59.08,4.06 -62.01,2.21 -64.15,1.60"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="-50.84,11.42 -55.12,5.71 -56.55,-0.00 -55.12,-5.71 -50.84,-11.42"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="-50.84,11.42 -55.39,5.73 -56.00,1.66 -52.69,-0.79 -45.45,-1.60"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="-45.45,1.60 -46.83,1.76"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="-45.45,1.60 -64.15,1.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="8.02" length="6.32" width="3.20" shape="-45.45,1.60 -51.73,0.89"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="-46.83,1.76 -49.65,2.07 -51.57,3.49 -51.22,5.85 -48.58,9.16"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="8.02" length="16.49" width="3.20" shape="-51.73,0.89 -52.69,0.79 -56.00,-1.66 -55.39,-5.73 -50.84,-11.42"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="-48.58,-9.16 -51.22,-5.85 -51.57,-3.49 -49.65,-2.07 -45.45,-1.60"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="9.60" length="20.89" width="3.20" shape="-48.58,-9.16 -52.01,-4.58 -53.16,-0.00 -52.01,4.58 -48.58,9.16"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="13.89" length="19.22" width="3.20" shape="-48.58,-9.16 -53.59,-4.45 -57.85,-1.09 -61.37,0.93 -64.15,1.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="13.43" length="12.75" width="3.20" shape="-64.15,-1.60 -62.01,-2.21 -59.08,-4.06 -55.36,-7.13 -53.74,-8.66"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="-64.15,-1.60 -45.45,-1.60"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="13.89" length="2.86" width="3.20" shape="-64.15,-1.60 -61.37,-0.93"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" disallow="pedestrian" speed="13.43" length="4.00" width="3.20" shape="-53.74,-8.66 -50.84,-11.42"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="13.89" length="16.36" width="3.20" shape="-61.37,-0.93 -57.85,1.09 -53.59,4.45 -48.58,9.16"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-48.86,6.61 -53.39,11.14" outlineShape="-47.45,8.03 -51.97,12.55 -52.04,12.62 -54.84,9.76 -50.27,5.20 -48.80,3.84 -49.36,4.41 -49.37,5.35 -48.73,6.55"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3A1 A1B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-47.45,-3.20 -47.45,3.20" outlineShape="-45.45,-3.20 -45.45,3.20 -47.40,3.33 -48.70,3.74 -49.36,4.41 -49.37,5.20 -49.45,3.20 -49.45,-3.20 -49.37,-5.20 -49.36,-4.41 -48.70,-3.74 -47.40,-3.33"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-53.39,-11.14 -48.86,-6.61" outlineShape="-51.97,-12.55 -47.45,-8.03 -47.38,-7.96 -47.45,-8.03 -48.73,-6.55 -49.37,-5.35 -49.36,-4.41 -48.80,-3.84 -50.27,-5.20 -54.80,-9.73"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-62.15,3.20 -62.15,-3.20" outlineShape="-64.15,3.20 -64.15,-3.30 -64.15,-3.20 -63.03,-3.46 -61.54,-4.24 -60.15,-5.22 -60.15,5.22 -61.54,4.24 -63.03,3.46"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="-64.15,3.20 -64.15,5.20 -53.39,13.97 -51.97,12.55 -54.91,9.70 -57.48,7.36 -59.69,5.54 -61.54,4.24 -63.03,3.46"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-47.45,8.03 -46.03,6.61 -45.45,5.20 -45.45,3.20 -47.40,3.33 -48.70,3.74 -49.36,4.41 -49.37,5.35 -48.73,6.55"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-45.45,-3.20 -45.45,-5.20 -46.03,-6.61 -47.45,-8.03 -48.73,-6.55 -49.37,-5.35 -49.36,-4.41 -48.70,-3.74 -47.40,-3.33"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="-51.97,-12.55 -53.39,-13.97 -64.15,-5.20 -64.15,-3.20 -63.03,-3.46 -61.54,-4.24 -59.69,-5.54 -57.48,-7.36 -54.91,-9.70"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="-1.60,-45.45 -1.76,-46.83"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="-1.60,-45.45 -1.60,-64.15"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" disallow="pedestrian" speed="8.02" length="6.32" width="3.20" shape="-1.60,-45.45 -0.89,-51.73"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="-1.76,-46.83 -2.07,-49.65 -3.49,-51.57 -5.85,-51.22 -9.16,-48.58"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" disallow="pedestrian" speed="8.02" length="16.49" width="3.20" shape="-0.89,-51.73 -0.79,-52.69 1.66,-56.00 5.73,-55.39 11.42,-50.84"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="9.16,-48.58 5.85,-51.22 3.49,-51.57 2.07,-49.65 1.60,-45.45"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="9.60" length="20.89" width="3.20" shape="9.16,-48.58 4.58,-52.01 0.00,-53.16 -4.58,-52.01 -9.16,-48.58"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.22" width="3.20" shape="9.16,-48.58 4.45,-53.59 1.09,-57.85 -0.93,-61.37 -1.60,-64.15"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" disallow="pedestrian" speed="13.43" length="12.75" width="3.20" shape="1.60,-64.15 2.21,-62.01 4.06,-59.08 7.13,-55.36 8.66,-53.74"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="13.89" length="18.71" width="3.20" shape="1.60,-64.15 1.60,-45.45"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="13.89" length="2.86" width="3.20" shape="1.60,-64.15 0.93,-61.37"/>
    </edge>
    <edge id=":B4_14" function="internal">
        <lane id=":B4_14_0" index="0" disallow="pedestrian" speed="13.43" length="4.00" width="3.20" shape="8.66,-53.74 11.42,-50.84"/>
    </edge>
    <edge id=":B4_15" function="internal">
        <lane id=":B4_15_0" index="0" disallow="pedestrian" speed="13.89" length="16.36" width="3.20" shape="0.93,-61.37 -1.09,-57.85 -4.45,-53.59 -9.16,-48.58"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="13.43" length="16.75" width="3.20" shape="-11.42,-50.84 -7.13,-55.36 -4.06,-59.08 -2.21,-62.01 -1.60,-64.15"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="-11.42,-50.84 -5.71,-55.12 0.00,-56.55 5.71,-55.12 11.42,-50.84"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="-11.42,-50.84 -5.73,-55.39 -1.66,-56.00 0.79,-52.69 1.60,-45.45"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4A1 A1B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,-47.45 -3.20,-47.45" outlineShape="3.20,-45.45 -3.20,-45.45 -3.33,-47.40 -3.74,-48.70 -4.41,-49.36 -5.20,-49.37 -3.20,-49.45 3.20,-49.45 5.20,-49.37 4.41,-49.36 3.74,-48.70 3.33,-47.40"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4B1 B1B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.14,-53.39 6.61,-48.86" outlineShape="12.55,-51.97 8.03,-47.45 7.96,-47.38 8.03,-47.45 6.55,-48.73 5.35,-49.37 4.41,-49.36 3.84,-48.80 5.20,-50.27 9.73,-54.80"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-62.15 3.20,-62.15" outlineShape="-3.20,-64.15 3.30,-64.15 3.20,-64.15 3.46,-63.03 4.24,-61.54 5.22,-60.15 -5.22,-60.15 -4.24,-61.54 -3.46,-63.03"/>
    </edge>
    <edge id=":B4_c3" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-6.61,-48.86 -11.14,-53.39" outlineShape="-8.03,-47.45 -12.55,-51.97 -12.62,-52.04 -9.76,-54.84 -5.20,-50.27 -3.84,-48.80 -4.41,-49.36 -5.35,-49.37 -6.55,-48.73"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-8.03,-47.45 -6.61,-46.03 -5.20,-45.45 -3.20,-45.45 -3.33,-47.40 -3.74,-48.70 -4.41,-49.36 -5.35,-49.37 -6.55,-48.73"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="3.20,-45.45 5.20,-45.45 6.61,-46.03 8.03,-47.45 6.55,-48.73 5.35,-49.37 4.41,-49.36 3.74,-48.70 3.33,-47.40"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="12.55,-51.97 13.97,-53.39 5.20,-64.15 3.20,-64.15 3.46,-63.03 4.24,-61.54 5.54,-59.69 7.36,-57.48 9.70,-54.91"/>
    </edge>
    <edge id=":B4_w3" function="walkingarea">
        <lane id=":B4_w3_0" index="0" allow="pedestrian" speed="2.78" length="9.59" width="4.00" shape="-3.20,-64.15 -5.20,-64.15 -13.97,-53.39 -12.55,-51.97 -9.70,-54.91 -7.36,-57.48 -5.54,-59.69 -4.24,-61.54 -3.46,-63.03"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="110.84,-11.42 115.12,-5.71 116.55,0.00 115.12,5.71 110.84,11.42"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="8.02" length="11.16" width="3.20" shape="110.84,-11.42 115.39,-5.73 115.97,-1.90"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" width="3.20" shape="115.97,-1.90 116.00,-1.66 112.69,0.79 105.45,1.60"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="105.45,-1.60 109.65,-2.07 111.57,-3.49 111.22,-5.85 108.58,-9.16"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="105.45,-1.60 112.69,-0.79 116.00,1.66 115.39,5.73 110.84,11.42"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="108.58,9.16 109.45,8.07"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="9.60" length="16.85" width="3.20" shape="108.58,9.16 112.01,4.58 113.16,0.00 112.01,-4.58 111.00,-5.93"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="109.45,8.07 111.22,5.85 111.57,3.49 109.65,2.07 105.45,1.60"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="9.60" length="4.04" width="3.20" shape="111.00,-5.93 108.58,-9.16"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C4 C4C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="108.86,-6.61 113.39,-11.14" outlineShape="107.45,-8.03 111.97,-12.55 115.96,-10.88 113.39,-13.97 112.04,-12.62 114.80,-9.73 110.27,-5.20 108.80,-3.84 109.36,-4.41 109.37,-5.35 108.73,-6.55"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="107.45,3.20 107.45,-3.20" outlineShape="105.45,3.20 105.45,-3.20 107.40,-3.33 108.70,-3.74 109.36,-4.41 109.37,-5.20 109.45,-3.20 109.45,3.20 109.37,5.20 109.36,4.41 108.70,3.74 107.40,3.33"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="113.39,11.14 108.86,6.61" outlineShape="111.97,12.55 107.38,7.96 108.73,6.55 109.37,5.35 109.36,4.41 108.80,3.84 110.27,5.20 114.80,9.73 114.54,9.47"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.02" width="4.00" shape="111.97,12.55 113.39,13.97 117.27,9.31 119.59,4.66 120.37,0.00 119.59,-4.66 117.27,-9.31 113.39,-13.97 111.97,-12.55 115.46,-8.37 117.55,-4.18 118.25,0.00 117.55,4.18 115.46,8.37"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="107.45,-8.03 106.03,-6.61 105.45,-5.20 105.45,-3.20 107.40,-3.33 108.70,-3.74 109.36,-4.41 109.37,-5.35 108.73,-6.55"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="105.45,3.20 105.45,5.20 106.03,6.61 107.45,8.03 108.73,6.55 109.37,5.35 109.36,4.41 108.70,3.74 107.40,3.33"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="11.42,110.84 5.71,115.12 -0.00,116.55 -5.71,115.12 -11.42,110.84"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="8.02" length="11.16" width="3.20" shape="11.42,110.84 5.73,115.39 1.90,115.97"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" width="3.20" shape="1.90,115.97 1.66,116.00 -0.79,112.69 -1.60,105.45"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="1.60,105.45 2.07,109.65 3.49,111.57 5.85,111.22 9.16,108.58"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="1.60,105.45 0.79,112.69 -1.66,116.00 -5.73,115.39 -11.42,110.84"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="-9.16,108.58 -8.07,109.45"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="9.60" length="16.85" width="3.20" shape="-9.16,108.58 -4.58,112.01 -0.00,113.16 4.58,112.01 5.93,111.00"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="-8.07,109.45 -5.85,111.22 -3.49,111.57 -2.07,109.65 -1.60,105.45"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="9.60" length="4.04" width="3.20" shape="5.93,111.00 9.16,108.58"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="6.61,108.86 11.14,113.39" outlineShape="8.03,107.45 12.55,111.97 10.88,115.96 13.97,113.39 12.62,112.04 9.73,114.80 5.20,110.27 3.84,108.80 4.41,109.36 5.35,109.37 6.55,108.73"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,107.45 3.20,107.45" outlineShape="-3.20,105.45 3.20,105.45 3.33,107.40 3.74,108.70 4.41,109.36 5.20,109.37 3.20,109.45 -3.20,109.45 -5.20,109.37 -4.41,109.36 -3.74,108.70 -3.33,107.40"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-11.14,113.39 -6.61,108.86" outlineShape="-12.55,111.97 -7.96,107.38 -6.55,108.73 -5.35,109.37 -4.41,109.36 -3.84,108.80 -5.20,110.27 -9.73,114.80 -9.47,114.54"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.02" width="4.00" shape="-12.55,111.97 -13.97,113.39 -9.31,117.27 -4.66,119.59 -0.00,120.37 4.66,119.59 9.31,117.27 13.97,113.39 12.55,111.97 8.37,115.46 4.18,117.55 -0.00,118.25 -4.18,117.55 -8.37,115.46"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="8.03,107.45 6.61,106.03 5.20,105.45 3.20,105.45 3.33,107.40 3.74,108.70 4.41,109.36 5.35,109.37 6.55,108.73"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-3.20,105.45 -5.20,105.45 -6.61,106.03 -8.03,107.45 -6.55,108.73 -5.35,109.37 -4.41,109.36 -3.74,108.70 -3.33,107.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="-110.84,11.42 -115.12,5.71 -116.55,-0.00 -115.12,-5.71 -110.84,-11.42"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="8.02" length="11.16" width="3.20" shape="-110.84,11.42 -115.39,5.73 -115.97,1.90"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" width="3.20" shape="-115.97,1.90 -116.00,1.66 -112.69,-0.79 -105.45,-1.60"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="-105.45,1.60 -109.65,2.07 -111.57,3.49 -111.22,5.85 -108.58,9.16"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="-105.45,1.60 -112.69,0.79 -116.00,-1.66 -115.39,-5.73 -110.84,-11.42"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="-108.58,-9.16 -109.45,-8.07"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="9.60" length="16.85" width="3.20" shape="-108.58,-9.16 -112.01,-4.58 -113.16,-0.00 -112.01,4.58 -111.00,5.93"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="-109.45,-8.07 -111.22,-5.85 -111.57,-3.49 -109.65,-2.07 -105.45,-1.60"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="9.60" length="4.04" width="3.20" shape="-111.00,5.93 -108.58,9.16"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-108.86,6.61 -113.39,11.14" outlineShape="-107.45,8.03 -111.97,12.55 -115.96,10.88 -113.39,13.97 -112.04,12.62 -114.80,9.73 -110.27,5.20 -108.80,3.84 -109.36,4.41 -109.37,5.35 -108.73,6.55"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-107.45,-3.20 -107.45,3.20" outlineShape="-105.45,-3.20 -105.45,3.20 -107.40,3.33 -108.70,3.74 -109.36,4.41 -109.37,5.20 -109.45,3.20 -109.45,-3.20 -109.37,-5.20 -109.36,-4.41 -108.70,-3.74 -107.40,-3.33"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-113.39,-11.14 -108.86,-6.61" outlineShape="-111.97,-12.55 -107.38,-7.96 -108.73,-6.55 -109.37,-5.35 -109.36,-4.41 -108.80,-3.84 -110.27,-5.20 -114.80,-9.73 -114.54,-9.47"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.02" width="4.00" shape="-111.97,-12.55 -113.39,-13.97 -117.27,-9.31 -119.59,-4.66 -120.37,-0.00 -119.59,4.66 -117.27,9.31 -113.39,13.97 -111.97,12.55 -115.46,8.37 -117.55,4.18 -118.25,-0.00 -117.55,-4.18 -115.46,-8.37"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-107.45,8.03 -106.03,6.61 -105.45,5.20 -105.45,3.20 -107.40,3.33 -108.70,3.74 -109.36,4.41 -109.37,5.35 -108.73,6.55"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-105.45,-3.20 -105.45,-5.20 -106.03,-6.61 -107.45,-8.03 -108.73,-6.55 -109.37,-5.35 -109.36,-4.41 -108.70,-3.74 -107.40,-3.33"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" width="3.20" shape="-1.60,-105.45 -2.07,-109.65 -3.49,-111.57 -5.85,-111.22 -9.16,-108.58"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="8.02" length="22.81" width="3.20" shape="-1.60,-105.45 -0.79,-112.69 1.66,-116.00 5.73,-115.39 11.42,-110.84"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" disallow="pedestrian" speed="6.26" length="1.39" width="3.20" shape="9.16,-108.58 8.07,-109.45"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="9.60" length="16.85" width="3.20" shape="9.16,-108.58 4.58,-112.01 0.00,-113.16 -4.58,-112.01 -5.93,-111.00"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" disallow="pedestrian" speed="6.26" length="11.85" width="3.20" shape="8.07,-109.45 5.85,-111.22 3.49,-111.57 2.07,-109.65 1.60,-105.45"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="9.60" length="4.04" width="3.20" shape="-5.93,-111.00 -9.16,-108.58"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="10.67" length="26.05" width="3.20" shape="-11.42,-110.84 -5.71,-115.12 0.00,-116.55 5.71,-115.12 11.42,-110.84"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="8.02" length="11.16" width="3.20" shape="-11.42,-110.84 -5.73,-115.39 -1.90,-115.97"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" width="3.20" shape="-1.90,-115.97 -1.66,-116.00 0.79,-112.69 1.60,-105.45"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,-107.45 -3.20,-107.45" outlineShape="3.20,-105.45 -3.20,-105.45 -3.33,-107.40 -3.74,-108.70 -4.41,-109.36 -5.20,-109.37 -3.20,-109.45 3.20,-109.45 5.20,-109.37 4.41,-109.36 3.74,-108.70 3.33,-107.40"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4C1 C1C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.14,-113.39 6.61,-108.86" outlineShape="12.55,-111.97 7.96,-107.38 6.55,-108.73 5.35,-109.37 4.41,-109.36 3.84,-108.80 5.20,-110.27 9.73,-114.80 9.47,-114.54"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-6.61,-108.86 -11.14,-113.39" outlineShape="-8.03,-107.45 -12.55,-111.97 -10.88,-115.96 -13.97,-113.39 -12.62,-112.04 -9.73,-114.80 -5.20,-110.27 -3.84,-108.80 -4.41,-109.36 -5.35,-109.37 -6.55,-108.73"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="-8.03,-107.45 -6.61,-106.03 -5.20,-105.45 -3.20,-105.45 -3.33,-107.40 -3.74,-108.70 -4.41,-109.36 -5.35,-109.37 -6.55,-108.73"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="3.20,-105.45 5.20,-105.45 6.61,-106.03 8.03,-107.45 6.55,-108.73 5.35,-109.37 4.41,-109.36 3.74,-108.70 3.33,-107.40"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="17.02" width="4.00" shape="12.55,-111.97 13.97,-113.39 9.31,-117.27 4.66,-119.59 0.00,-120.37 -4.66,-119.59 -9.31,-117.27 -13.97,-113.39 -12.55,-111.97 -8.37,-115.46 -4.18,-117.55 0.00,-118.25 4.18,-117.55 8.37,-115.46"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="7.20,-4.20 45.45,-4.20"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="7.20,-1.60 45.45,-1.60"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="4.20,7.20 4.20,45.45"/>
        <lane id="A1B2_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="1.60,7.20 1.60,45.45"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="-7.20,4.20 -45.45,4.20"/>
        <lane id="A1B3_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="-7.20,1.60 -45.45,1.60"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="-4.20,-7.20 -4.20,-45.45"/>
        <lane id="A1B4_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="-1.60,-7.20 -1.60,-45.45"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="45.45,4.20 7.20,4.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="45.45,1.60 7.20,1.60"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="52.68,13.26 13.26,52.68"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="50.84,11.42 11.42,50.84"/>
    </edge>
    <edge id="B1B4" from="B1" to="B4" priority="-1">
        <lane id="B1B4_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="46.74,-7.32 7.32,-46.74"/>
        <lane id="B1B4_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="48.58,-9.16 9.16,-48.58"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="64.15,-4.20 105.45,-4.20"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="64.15,-1.60 105.45,-1.60"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="-4.20,45.45 -4.20,7.20"/>
        <lane id="B2A1_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="-1.60,45.45 -1.60,7.20"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="7.32,46.74 46.74,7.32"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="9.16,48.58 48.58,9.16"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="-13.26,52.68 -52.68,13.26"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="-11.42,50.84 -50.84,11.42"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="4.20,64.15 4.20,105.45"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="1.60,64.15 1.60,105.45"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="-45.45,-4.20 -7.20,-4.20"/>
        <lane id="B3A1_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="-45.45,-1.60 -7.20,-1.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="-46.74,7.32 -7.32,46.74"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="-48.58,9.16 -9.16,48.58"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="-52.68,-13.26 -13.26,-52.68"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="-50.84,-11.42 -11.42,-50.84"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="-64.15,4.20 -105.45,4.20"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="-64.15,1.60 -105.45,1.60"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" allow="pedestrian" speed="13.89" length="38.25" width="2.00" shape="4.20,-45.45 4.20,-7.20"/>
        <lane id="B4A1_1" index="1" disallow="pedestrian" speed="13.89" length="38.25" width="3.20" shape="1.60,-45.45 1.60,-7.20"/>
    </edge>
    <edge id="B4B1" from="B4" to="B1" priority="-1">
        <lane id="B4B1_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="13.26,-52.68 52.68,-13.26"/>
        <lane id="B4B1_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="11.42,-50.84 50.84,-11.42"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="13.89" length="55.74" width="2.00" shape="-7.32,-46.74 -46.74,-7.32"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="13.89" length="55.74" width="3.20" shape="-9.16,-48.58 -48.58,-9.16"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="-4.20,-64.15 -4.20,-105.45"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="-1.60,-64.15 -1.60,-105.45"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="105.45,4.20 64.15,4.20"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="105.45,1.60 64.15,1.60"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="112.68,13.26 13.26,112.68"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="110.84,11.42 11.42,110.84"/>
    </edge>
    <edge id="C1C4" from="C1" to="C4" priority="-1">
        <lane id="C1C4_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="106.74,-7.32 7.32,-106.74"/>
        <lane id="C1C4_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="108.58,-9.16 9.16,-108.58"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="-4.20,105.45 -4.20,64.15"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="-1.60,105.45 -1.60,64.15"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="7.32,106.74 106.74,7.32"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="9.16,108.58 108.58,9.16"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="-13.26,112.68 -112.68,13.26"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="-11.42,110.84 -110.84,11.42"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="-105.45,-4.20 -64.15,-4.20"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="-105.45,-1.60 -64.15,-1.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="-106.74,7.32 -7.32,106.74"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="-108.58,9.16 -9.16,108.58"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="-112.68,-13.26 -13.26,-112.68"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="-110.84,-11.42 -11.42,-110.84"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="13.89" length="41.29" width="2.00" shape="4.20,-105.45 4.20,-64.15"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="13.89" length="41.29" width="3.20" shape="1.60,-105.45 1.60,-64.15"/>
    </edge>
    <edge id="C4C1" from="C4" to="C1" priority="-1">
        <lane id="C4C1_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="13.26,-112.68 112.68,-13.26"/>
        <lane id="C4C1_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="11.42,-110.84 110.84,-11.42"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="13.89" length="140.60" width="2.00" shape="-7.32,-106.74 -106.74,-7.32"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="13.89" length="140.60" width="3.20" shape="-9.16,-108.58 -108.58,-9.16"/>
    </edge>

    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="17" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="17" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>

    <junction id="A1" type="traffic_light" x="0.00" y="0.00" incLanes="B2A1_0 B2A1_1 B1A1_0 B1A1_1 B4A1_0 B4A1_1 B3A1_0 B3A1_1 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_12_0 :A1_1_0 :A1_13_0 :A1_14_0 :A1_4_0 :A1_15_0 :A1_16_0 :A1_7_0 :A1_17_0 :A1_18_0 :A1_10_0 :A1_19_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="-5.20,7.20 5.20,7.20 5.42,6.09 5.70,5.70 6.09,5.42 6.59,5.26 7.20,5.20 7.20,-5.20 6.09,-5.42 5.70,-5.70 5.42,-6.09 5.26,-6.59 5.20,-7.20 -5.20,-7.20 -5.42,-6.09 -5.70,-5.70 -6.09,-5.42 -6.59,-5.26 -7.20,-5.20 -7.20,5.20 -6.09,5.42 -5.70,5.70 -5.42,6.09 -5.26,6.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="60.00" y="0.00" incLanes="C1B1_0 C1B1_1 B4B1_0 B4B1_1 A1B1_0 A1B1_1 B2B1_0 B2B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_14_0 :B1_7_0 :B1_15_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="64.15,5.20 64.15,-5.20 61.29,-5.51 59.37,-6.38 58.01,-7.74 56.82,-9.51 55.41,-11.61 53.39,-13.97 46.03,-6.61 46.60,-5.83 46.59,-5.55 46.40,-5.36 46.02,-5.24 45.45,-5.20 45.45,5.20 46.40,5.36 46.59,5.55 46.60,5.83 46.41,6.18 46.03,6.61 53.39,13.97 56.12,11.29 58.48,9.10 60.46,7.39 62.07,6.17 63.30,5.44">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="0.00" y="60.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A1B2_0 A1B2_1 B3B2_0 B3B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_14_0 :B2_7_0 :B2_15_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="-5.20,64.15 5.20,64.15 5.51,61.29 6.38,59.37 7.74,58.01 9.51,56.82 11.61,55.41 13.97,53.39 6.61,46.03 5.83,46.60 5.55,46.59 5.36,46.40 5.24,46.02 5.20,45.45 -5.20,45.45 -5.36,46.40 -5.55,46.59 -5.83,46.60 -6.18,46.41 -6.61,46.03 -13.97,53.39 -11.61,55.41 -9.51,56.82 -7.74,58.01 -6.38,59.37 -5.51,61.29">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="-60.00" y="0.00" incLanes="B2B3_0 B2B3_1 A1B3_0 A1B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_12_0 :B3_4_0 :B3_13_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_14_0 :B3_10_0 :B3_15_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="-53.39,13.97 -46.03,6.61 -46.60,5.83 -46.59,5.55 -46.40,5.36 -46.02,5.24 -45.45,5.20 -45.45,-5.20 -46.40,-5.36 -46.59,-5.55 -46.60,-5.83 -46.41,-6.18 -46.03,-6.61 -53.39,-13.97 -56.12,-11.29 -58.48,-9.10 -60.46,-7.39 -62.07,-6.17 -63.30,-5.44 -64.15,-5.20 -64.15,5.20 -61.29,5.51 -59.37,6.38 -58.01,7.74 -56.82,9.51 -55.41,11.61">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="-0.00" y="-60.00" incLanes="A1B4_0 A1B4_1 B1B4_0 B1B4_1 C4B4_0 C4B4_1 B3B4_0 B3B4_1 :B4_w1_0 :B4_w2_0 :B4_w3_0 :B4_w0_0" intLanes=":B4_12_0 :B4_1_0 :B4_13_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_14_0 :B4_7_0 :B4_15_0 :B4_9_0 :B4_10_0 :B4_11_0 :B4_c0_0 :B4_c1_0 :B4_c2_0 :B4_c3_0" shape="-5.20,-45.45 5.20,-45.45 5.36,-46.40 5.55,-46.59 5.83,-46.60 6.18,-46.41 6.61,-46.03 13.97,-53.39 11.29,-56.12 9.10,-58.48 7.39,-60.46 6.17,-62.07 5.44,-63.30 5.20,-64.15 -5.20,-64.15 -6.17,-62.07 -7.39,-60.46 -9.10,-58.48 -11.29,-56.12 -13.97,-53.39 -6.61,-46.03 -5.83,-46.60 -5.55,-46.59 -5.36,-46.40 -5.24,-46.02">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="120.00" y="0.00" incLanes="C4C1_0 C4C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_0_0 :C1_6_0 :C1_2_0 :C1_3_0 :C1_7_0 :C1_8_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="113.39,-13.97 106.03,-6.61 106.60,-5.83 106.59,-5.55 106.40,-5.36 106.02,-5.24 105.45,-5.20 105.45,5.20 106.40,5.36 106.59,5.55 106.60,5.83 106.41,6.18 106.03,6.61 113.39,13.97 117.27,9.31 119.59,4.66 120.37,0.00 119.59,-4.66 117.27,-9.31">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="0.00" y="120.00" incLanes="C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1 :C2_w1_0 :C2_w2_0 :C2_w0_0" intLanes=":C2_0_0 :C2_6_0 :C2_2_0 :C2_3_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c1_0 :C2_c2_0" shape="13.97,113.39 6.61,106.03 5.83,106.60 5.55,106.59 5.36,106.40 5.24,106.02 5.20,105.45 -5.20,105.45 -5.36,106.40 -5.55,106.59 -5.83,106.60 -6.18,106.41 -6.61,106.03 -13.97,113.39 -9.31,117.27 -4.66,119.59 -0.00,120.37 4.66,119.59 9.31,117.27">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="-120.00" y="0.00" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 :C3_w1_0 :C3_w2_0 :C3_w0_0" intLanes=":C3_0_0 :C3_6_0 :C3_2_0 :C3_3_0 :C3_7_0 :C3_8_0 :C3_c0_0 :C3_c1_0 :C3_c2_0" shape="-113.39,13.97 -106.03,6.61 -106.60,5.83 -106.59,5.55 -106.40,5.36 -106.02,5.24 -105.45,5.20 -105.45,-5.20 -106.40,-5.36 -106.59,-5.55 -106.60,-5.83 -106.41,-6.18 -106.03,-6.61 -113.39,-13.97 -117.27,-9.31 -119.59,-4.66 -120.37,-0.00 -119.59,4.66 -117.27,9.31">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="1"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="C4" type="priority" x="-0.00" y="-120.00" incLanes="B4C4_0 B4C4_1 C1C4_0 C1C4_1 C3C4_0 C3C4_1 :C4_w1_0 :C4_w2_0 :C4_w0_0" intLanes=":C4_0_0 :C4_1_0 :C4_6_0 :C4_7_0 :C4_4_0 :C4_8_0 :C4_c0_0 :C4_c1_0 :C4_c2_0" shape="-5.20,-105.45 5.20,-105.45 5.36,-106.40 5.55,-106.59 5.83,-106.60 6.18,-106.41 6.61,-106.03 13.97,-113.39 9.31,-117.27 4.66,-119.59 0.00,-120.37 -4.66,-119.59 -9.31,-117.27 -13.97,-113.39 -6.61,-106.03 -5.83,-106.60 -5.55,-106.59 -5.36,-106.40 -5.24,-106.02">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="1"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>

    <junction id=":A1_12_0" type="internal" x="-3.20" y="2.88" incLanes=":A1_0_0" intLanes=":A1_4_0 :A1_8_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_13_0" type="internal" x="-0.96" y="3.20" incLanes=":A1_2_0 B4A1_1" intLanes=":A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_10_0 :A1_11_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_14_0" type="internal" x="2.88" y="3.20" incLanes=":A1_3_0" intLanes=":A1_7_0 :A1_11_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_15_0" type="internal" x="3.20" y="0.96" incLanes=":A1_5_0 B3A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_16_0" type="internal" x="3.20" y="-2.88" incLanes=":A1_6_0" intLanes=":A1_2_0 :A1_10_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_17_0" type="internal" x="0.96" y="-3.20" incLanes=":A1_8_0 B2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_4_0 :A1_5_0 :A1_10_0 :A1_11_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_18_0" type="internal" x="-2.88" y="-3.20" incLanes=":A1_9_0" intLanes=":A1_1_0 :A1_5_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_19_0" type="internal" x="-3.20" y="-0.96" incLanes=":A1_11_0 B1A1_1" intLanes=":A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":B1_12_0" type="internal" x="53.74" y="8.66" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="61.37" y="0.93" incLanes=":B1_2_0 A1B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="46.83" y="-1.76" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_15_0" type="internal" x="51.73" y="-0.89" incLanes=":B1_8_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="-8.66" y="53.74" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="-0.93" y="61.37" incLanes=":B2_2_0 A1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="1.76" y="46.83" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_15_0" type="internal" x="0.89" y="51.73" incLanes=":B2_8_0 C2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B3_12_0" type="internal" x="-46.83" y="1.76" incLanes=":B3_3_0" intLanes=":B3_7_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_13_0" type="internal" x="-51.73" y="0.89" incLanes=":B3_5_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_14_0" type="internal" x="-53.74" y="-8.66" incLanes=":B3_9_0" intLanes=":B3_1_0 :B3_5_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_15_0" type="internal" x="-61.37" y="-0.93" incLanes=":B3_11_0 A1B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_12_0" type="internal" x="-1.76" y="-46.83" incLanes=":B4_0_0" intLanes=":B4_4_0 :B4_8_0 :B4_c0_0 :B4_c3_0"/>
    <junction id=":B4_13_0" type="internal" x="-0.89" y="-51.73" incLanes=":B4_2_0 C4B4_1" intLanes=":B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_10_0 :B4_11_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_14_0" type="internal" x="8.66" y="-53.74" incLanes=":B4_6_0" intLanes=":B4_2_0 :B4_10_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_15_0" type="internal" x="0.93" y="-61.37" incLanes=":B4_8_0 A1B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_4_0 :B4_5_0 :B4_10_0 :B4_11_0 :B4_c2_0 :B4_c3_0"/>
    <junction id=":C1_6_0" type="internal" x="115.97" y="-1.90" incLanes=":C1_1_0 C2C1_1" intLanes=":C1_3_0 :C1_4_0 :C1_5_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_7_0" type="internal" x="109.45" y="8.07" incLanes=":C1_4_0" intLanes=":C1_1_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_8_0" type="internal" x="111.00" y="-5.93" incLanes=":C1_5_0" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_c0_0 :C1_c2_0"/>
    <junction id=":C2_6_0" type="internal" x="1.90" y="115.97" incLanes=":C2_1_0 C3C2_1" intLanes=":C2_3_0 :C2_4_0 :C2_5_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_7_0" type="internal" x="-8.07" y="109.45" incLanes=":C2_4_0" intLanes=":C2_1_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_8_0" type="internal" x="5.93" y="111.00" incLanes=":C2_5_0" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_c0_0 :C2_c2_0"/>
    <junction id=":C3_6_0" type="internal" x="-115.97" y="1.90" incLanes=":C3_1_0 C4C3_1" intLanes=":C3_3_0 :C3_4_0 :C3_5_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_7_0" type="internal" x="-109.45" y="-8.07" incLanes=":C3_4_0" intLanes=":C3_1_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_8_0" type="internal" x="-111.00" y="5.93" incLanes=":C3_5_0" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_c0_0 :C3_c2_0"/>
    <junction id=":C4_6_0" type="internal" x="8.07" y="-109.45" incLanes=":C4_2_0" intLanes=":C4_5_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_7_0" type="internal" x="-5.93" y="-111.00" incLanes=":C4_3_0" intLanes=":C4_0_0 :C4_1_0 :C4_5_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_8_0" type="internal" x="-1.90" y="-115.97" incLanes=":C4_5_0 C1C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_3_0 :C4_c0_0 :C4_c2_0"/>

    <connection from="A1B1" to="B1B4" fromLane="1" toLane="1" via=":B1_6_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_7_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_8_0" dir="l" state="m"/>
    <connection from="A1B2" to="B2B1" fromLane="1" toLane="1" via=":B2_6_0" dir="r" state="m"/>
    <connection from="A1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_7_0" dir="s" state="M"/>
    <connection from="A1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from="A1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_3_0" dir="r" state="m"/>
    <connection from="A1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_4_0" dir="s" state="M"/>
    <connection from="A1B3" to="B3B4" fromLane="1" toLane="1" via=":B3_5_0" dir="l" state="m"/>
    <connection from="A1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_0_0" dir="r" state="m"/>
    <connection from="A1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_1_0" dir="s" state="M"/>
    <connection from="A1B4" to="B4B1" fromLane="1" toLane="1" via=":B4_2_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1B2" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="r" state="o"/>
    <connection from="B1A1" to="A1B3" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="s" state="o"/>
    <connection from="B1A1" to="A1B4" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_4_0" dir="L" state="m"/>
    <connection from="B1B2" to="B2A1" fromLane="1" toLane="1" via=":B2_5_0" dir="l" state="m"/>
    <connection from="B1B4" to="B4A1" fromLane="1" toLane="1" via=":B4_3_0" dir="r" state="m"/>
    <connection from="B1B4" to="B4B3" fromLane="1" toLane="1" via=":B4_4_0" dir="R" state="m"/>
    <connection from="B1B4" to="B4C4" fromLane="1" toLane="1" via=":B4_5_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C4" fromLane="1" toLane="1" via=":C1_2_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" dir="l" state="m"/>
    <connection from="B2A1" to="A1B3" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2A1" to="A1B4" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_9_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1B4" fromLane="1" toLane="1" via=":B1_10_0" dir="R" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_0_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_1_0" dir="L" state="m"/>
    <connection from="B2B3" to="B3A1" fromLane="1" toLane="1" via=":B3_2_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_3_0" dir="l" state="m"/>
    <connection from="B3A1" to="A1B4" fromLane="1" toLane="1" via=":A1_9_0" tl="A1" linkIndex="9" dir="r" state="o"/>
    <connection from="B3A1" to="A1B1" fromLane="1" toLane="1" via=":A1_10_0" tl="A1" linkIndex="10" dir="s" state="o"/>
    <connection from="B3A1" to="A1B2" fromLane="1" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="B3B2" to="B2A1" fromLane="1" toLane="1" via=":B2_9_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_10_0" dir="R" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_9_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B1" fromLane="1" toLane="1" via=":B4_10_0" dir="L" state="m"/>
    <connection from="B3B4" to="B4A1" fromLane="1" toLane="1" via=":B4_11_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_2_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_3_0" dir="l" state="m"/>
    <connection from="B4A1" to="A1B1" fromLane="1" toLane="1" via=":A1_6_0" tl="A1" linkIndex="6" dir="r" state="o"/>
    <connection from="B4A1" to="A1B2" fromLane="1" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="s" state="o"/>
    <connection from="B4A1" to="A1B3" fromLane="1" toLane="1" via=":A1_8_0" tl="A1" linkIndex="8" dir="l" state="o"/>
    <connection from="B4B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="r" state="m"/>
    <connection from="B4B1" to="B1B2" fromLane="1" toLane="1" via=":B1_4_0" dir="L" state="m"/>
    <connection from="B4B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3A1" fromLane="1" toLane="1" via=":B3_6_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_7_0" dir="R" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_8_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_0_0" dir="r" state="m"/>
    <connection from="B4C4" to="C4C1" fromLane="1" toLane="1" via=":C4_1_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_0_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_1_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B4" fromLane="1" toLane="1" via=":B1_2_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_0_0" dir="L" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_1_0" dir="l" state="m"/>
    <connection from="C1C4" to="C4B4" fromLane="1" toLane="1" via=":C4_2_0" dir="r" state="m"/>
    <connection from="C1C4" to="C4C3" fromLane="1" toLane="1" via=":C4_3_0" dir="R" state="M"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_0_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A1" fromLane="1" toLane="1" via=":B2_1_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_4_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C4" fromLane="1" toLane="1" via=":C1_5_0" dir="R" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_0_0" dir="L" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_1_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_9_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A1" fromLane="1" toLane="1" via=":B3_10_0" dir="s" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_11_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_4_0" dir="r" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_5_0" dir="R" state="M"/>
    <connection from="C3C4" to="C4C1" fromLane="1" toLane="1" via=":C4_4_0" dir="L" state="M"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B1" fromLane="1" toLane="1" via=":B4_6_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4A1" fromLane="1" toLane="1" via=":B4_7_0" dir="s" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from="C4C1" to="C1C2" fromLane="1" toLane="1" via=":C1_0_0" dir="L" state="M"/>
    <connection from="C4C1" to="C1B1" fromLane="1" toLane="1" via=":C1_1_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_4_0" dir="r" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_5_0" dir="R" state="M"/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="1" via=":A1_12_0" dir="r" state="m"/>
    <connection from=":A1_12" to="A1B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_3" to="A1B2" fromLane="0" toLane="1" via=":A1_14_0" dir="r" state="m"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_4" to="A1B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B4" fromLane="0" toLane="1" via=":A1_15_0" dir="l" state="m"/>
    <connection from=":A1_15" to="A1B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="r" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_7" to="A1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_8" to="A1B3" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_9" to="A1B4" fromLane="0" toLane="1" via=":A1_18_0" dir="r" state="m"/>
    <connection from=":A1_18" to="A1B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B2" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from=":B1_12" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B4" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B4" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_9" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_10" to="B1B4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_9" to="B2A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from=":B3_12" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="1" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="1" via=":B3_14_0" dir="r" state="m"/>
    <connection from=":B3_14" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_10" to="B3A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_0" to="B4B3" fromLane="0" toLane="1" via=":B4_12_0" dir="r" state="m"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_1" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_2" to="B4B1" fromLane="0" toLane="1" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_3" to="B4A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":B4_5" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_6" to="B4B1" fromLane="0" toLane="1" via=":B4_14_0" dir="r" state="m"/>
    <connection from=":B4_14" to="B4B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_7" to="B4A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_8" to="B4B3" fromLane="0" toLane="1" via=":B4_15_0" dir="l" state="m"/>
    <connection from=":B4_15" to="B4B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_9" to="B4C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_10" to="B4B1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":B4_11" to="B4A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="1" via=":C1_6_0" dir="l" state="m"/>
    <connection from=":C1_6" to="C1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_2" to="C1C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="1" via=":C1_7_0" dir="r" state="m"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_5" to="C1C4" fromLane="0" toLane="1" via=":C1_8_0" dir="R" state="m"/>
    <connection from=":C1_8" to="C1C4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="1" via=":C2_6_0" dir="l" state="m"/>
    <connection from=":C2_6" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="1" via=":C2_7_0" dir="r" state="m"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="1" via=":C2_8_0" dir="R" state="m"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C3_0" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_1" to="C3B3" fromLane="0" toLane="1" via=":C3_6_0" dir="l" state="m"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_2" to="C3C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="1" via=":C3_7_0" dir="r" state="m"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="1" via=":C3_8_0" dir="R" state="m"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C4_0" to="C4C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="1" via=":C4_6_0" dir="r" state="m"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="1" via=":C4_7_0" dir="R" state="m"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":C4_4" to="C4C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="1" via=":C4_8_0" dir="l" state="m"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" tl="A1" linkIndex="15" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="12" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="13" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="14" dir="s" state="M"/>
    <connection from=":A1_w3" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w0" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w3" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w3" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w0" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w2" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B3_w3" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c3" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w0" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w1" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w2" to="B4B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w3" to=":B4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B4_w3" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w0" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w2" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w0" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C3_w2" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w0" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w1" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C4_w2" to="C4C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
