<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T12:57:28.667128+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <random_network>
        <rand value="true"/>
        <rand.iterations value="25"/>
        <rand.max-distance value="130"/>
        <rand.min-distance value="70"/>
        <rand.min-angle value="60"/>
    </random_network>

    <output>
        <output-file value="random.net.xml"/>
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
        <tls.guess value="true"/>
        <tls.guess.threshold value="50"/>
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

    <random_number>
        <seed value="7"/>
    </random_number>

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-213.58,-461.75,294.64,73.82" origBoundary="-213.58,-461.75,294.64,73.82" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="6.55" length="6.77" width="3.20" shape="-0.36,8.80 -1.22,6.12 -2.88,4.63 -4.59,4.43"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="13.89" length="13.34" width="3.20" shape="-0.36,8.80 -1.27,3.81 -2.57,0.50 -4.76,-2.35 -5.56,-3.14"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.38" width="3.20" shape="-0.36,8.80 -1.02,3.13 -0.94,-0.83 -0.01,-4.70 1.86,-10.12"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian" speed="6.55" length="4.12" width="3.20" shape="-4.59,4.43 -5.34,4.34 -8.59,5.23"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-5.56,-3.14 -8.39,-5.97"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.83" width="3.20" shape="4.88,-9.06 3.16,-4.07 2.29,-0.51 2.20,3.13 2.81,8.34"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.22" width="3.20" shape="4.88,-9.06 2.68,-4.32 -0.29,-0.35 -4.05,2.83 -5.03,3.35"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="7.78" length="13.80" width="3.20" shape="4.88,-9.06 2.47,-4.38 -0.54,-2.31 -4.16,-2.83 -5.14,-3.56"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian" speed="13.89" length="4.02" width="3.20" shape="-5.03,3.35 -8.59,5.23"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" disallow="pedestrian" speed="7.78" length="4.04" width="3.20" shape="-5.14,-3.56 -8.39,-5.97"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="6.19" length="6.54" width="3.20" shape="-6.15,-8.25 -3.60,-6.36 -1.41,-6.04 -0.46,-6.70"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="13.89" length="19.46" width="3.20" shape="-6.15,-8.25 -2.09,-4.19 0.36,-0.98 1.80,2.74 2.81,8.34"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="7.82" length="13.69" width="3.20" shape="-6.15,-8.25 -2.92,-4.11 -2.25,-0.48 -4.14,2.63 -5.10,3.19"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" width="3.20" shape="-0.46,-6.70 0.41,-7.30 1.86,-10.12"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian" speed="7.82" length="4.04" width="3.20" shape="-5.10,3.19 -8.59,5.23"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian" speed="6.24" length="6.60" width="3.20" shape="-9.79,2.26 -7.11,0.69 -5.98,-1.21 -6.22,-2.46"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian" speed="13.02" length="13.51" width="3.20" shape="-9.79,2.26 -5.87,0.19 -2.62,-2.57 -0.04,-6.01 0.17,-6.47"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian" speed="8.04" length="12.97" width="3.20" shape="-9.79,2.26 -4.85,0.95 -1.10,1.52 1.45,3.99 1.61,4.47"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian" speed="6.24" length="4.20" width="3.20" shape="-6.22,-2.46 -6.40,-3.42 -8.39,-5.97"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian" speed="13.02" length="4.02" width="3.20" shape="0.17,-6.47 1.86,-10.12"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian" speed="8.04" length="4.05" width="3.20" shape="1.61,4.47 2.81,8.34"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="3 -3">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="4.11,6.14 -2.22,7.04" outlineShape="4.40,8.12 -1.94,9.02 -2.04,9.04 -2.29,7.71 -2.90,6.76 -3.77,6.19 -4.61,6.04 -2.51,5.06 3.83,4.16 3.94,4.55"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="17 -17">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-0.31,-8.77 5.72,-6.65" outlineShape="0.35,-10.65 6.39,-8.53 5.19,-5.13 5.07,-4.75 -0.98,-6.88 -2.80,-7.94 -1.85,-7.91 -1.01,-8.36 -0.27,-9.27"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="71 -71">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-8.08,-3.42 -3.60,-8.00" outlineShape="-9.50,-4.82 -5.03,-9.40 -4.96,-9.47 -5.03,-9.40 -3.86,-8.43 -2.80,-7.94 -1.85,-7.91 -1.01,-8.36 -2.17,-6.60 -6.65,-2.02 -8.22,-0.69 -7.84,-1.57 -7.92,-2.56 -8.48,-3.64"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="5 -5">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-6.13,5.95 -8.55,0.03" outlineShape="-7.95,6.80 -10.44,0.69 -9.08,0.10 -8.22,-0.69 -7.84,-1.57 -7.92,-2.54 -6.69,-0.73 -4.28,5.20 -3.88,6.17 -4.91,5.99 -6.32,6.16"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.90" width="4.00" shape="-7.98,6.71 -7.23,8.56 -3.92,9.31 -1.94,9.02 -2.29,7.71 -2.90,6.76 -3.77,6.19 -4.91,5.99 -6.32,6.16"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.49" width="4.00" shape="4.40,8.12 6.38,7.83 8.27,-7.87 6.39,-8.53 5.19,-5.13 4.37,-2.54 3.90,-0.35 3.77,1.87 3.94,4.55"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="0.35,-10.65 -1.54,-11.31 -3.63,-10.83 -5.03,-9.40 -3.86,-8.43 -2.80,-7.94 -1.85,-7.91 -1.01,-8.36 -0.27,-9.27"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="4.00" shape="-9.50,-4.82 -10.90,-3.39 -11.15,-1.07 -10.40,0.78 -9.08,0.10 -8.22,-0.69 -7.84,-1.57 -7.92,-2.56 -8.48,-3.64"/>
    </edge>
    <edge id=":113_0" function="internal">
        <lane id=":113_0_0" index="0" disallow="pedestrian" speed="5.37" length="6.62" width="3.20" shape="-84.24,-239.37 -86.04,-239.86 -87.46,-239.60 -88.50,-238.61 -89.18,-236.87"/>
    </edge>
    <edge id=":113_1" function="internal">
        <lane id=":113_1_0" index="0" disallow="pedestrian" speed="7.10" length="12.50" width="3.20" shape="-92.29,-237.58 -91.03,-240.87 -89.05,-242.75 -86.36,-243.23 -82.97,-242.31"/>
    </edge>
    <edge id=":113_c0" function="crossing" crossingEdges="215 -215">
        <lane id=":113_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-84.17,-244.57 -86.71,-238.69" outlineShape="-82.33,-243.77 -84.87,-237.90 -85.56,-238.13 -86.16,-238.17 -86.66,-238.03 -87.07,-237.71 -87.39,-237.20 -87.44,-237.03 -88.54,-239.49 -86.00,-245.36 -86.24,-244.80 -85.23,-244.73"/>
    </edge>
    <edge id=":113_w0" function="walkingarea">
        <lane id=":113_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.06" width="4.00" shape="-87.62,-236.51 -85.67,-236.06 -84.87,-237.90 -85.56,-238.13 -86.16,-238.17 -86.66,-238.03 -87.07,-237.71 -87.39,-237.20"/>
    </edge>
    <edge id=":113_w1" function="walkingarea">
        <lane id=":113_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.71" width="4.00" shape="-82.33,-243.77 -81.54,-245.61 -85.12,-246.79 -88.22,-247.01 -90.84,-246.29 -92.98,-244.61 -94.63,-241.97 -95.80,-238.38 -93.85,-237.94 -92.91,-240.84 -91.57,-242.96 -89.85,-244.32 -87.73,-244.91 -85.23,-244.73"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="pedestrian" speed="8.16" length="4.64" width="3.20" shape="41.37,-117.47 41.79,-116.18 41.93,-115.23 41.79,-114.28 41.37,-112.98"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="pedestrian" speed="6.11" length="2.46" width="3.20" shape="38.35,-114.04 38.57,-114.73 38.64,-115.23 38.57,-115.73 38.35,-116.42"/>
    </edge>
    <edge id=":16_c0" function="crossing" crossingEdges="211 -211">
        <lane id=":16_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="37.50,-114.01 43.54,-116.11" outlineShape="36.84,-115.89 42.88,-118.00 45.56,-114.70 45.62,-115.22 45.53,-116.16 45.24,-117.25 44.77,-118.66 42.98,-118.03 44.20,-114.22 38.16,-112.12 36.84,-114.58 36.93,-114.85 36.98,-115.06 37.00,-115.23 36.98,-115.41 36.93,-115.62"/>
    </edge>
    <edge id=":16_w0" function="walkingarea">
        <lane id=":16_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.15" width="4.00" shape="42.88,-112.45 44.76,-111.79 45.24,-113.20 45.52,-114.29 45.62,-115.22 45.53,-116.16 45.24,-117.25 44.77,-118.66 42.88,-118.00 43.26,-116.86 43.49,-115.98 43.57,-115.23 43.49,-114.47 43.26,-113.59"/>
    </edge>
    <edge id=":16_w1" function="walkingarea">
        <lane id=":16_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.58" width="4.00" shape="36.84,-115.89 34.95,-115.24 36.84,-114.58 36.93,-114.85 36.98,-115.06 37.00,-115.23 36.98,-115.41 36.93,-115.62"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="7.41,74.27 5.43,74.56 15.73,73.08 13.75,73.37"/>
    </edge>
    <edge id=":203_w0" function="walkingarea">
        <lane id=":203_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-181.30,-76.83 -182.83,-78.13 -174.89,-71.41 -176.42,-72.71"/>
    </edge>
    <edge id=":210_0" function="internal">
        <lane id=":210_0_0" index="0" disallow="pedestrian" speed="9.28" length="4.37" width="3.20" shape="10.78,-195.65 9.99,-197.13 8.68,-198.51 8.04,-198.97"/>
    </edge>
    <edge id=":210_1" function="internal">
        <lane id=":210_1_0" index="0" disallow="pedestrian" speed="10.45" length="2.36" width="3.20" shape="10.78,-195.65 10.32,-197.97"/>
    </edge>
    <edge id=":210_6" function="internal">
        <lane id=":210_6_0" index="0" disallow="pedestrian" speed="9.28" length="4.03" width="3.20" shape="8.04,-198.97 6.87,-199.79 4.54,-200.96"/>
    </edge>
    <edge id=":210_7" function="internal">
        <lane id=":210_7_0" index="0" disallow="pedestrian" speed="10.45" length="8.69" width="3.20" shape="10.32,-197.97 10.48,-200.50 11.26,-203.25 12.67,-206.23"/>
    </edge>
    <edge id=":210_2" function="internal">
        <lane id=":210_2_0" index="0" disallow="pedestrian" speed="9.15" length="8.36" width="3.20" shape="15.46,-204.67 14.34,-202.33 13.68,-200.22 13.51,-198.35 13.80,-196.70"/>
    </edge>
    <edge id=":210_3" function="internal">
        <lane id=":210_3_0" index="0" disallow="pedestrian" speed="7.94" length="12.89" width="3.20" shape="15.46,-204.67 13.36,-201.89 10.84,-200.34 7.90,-200.03 4.54,-200.96"/>
    </edge>
    <edge id=":210_4" function="internal">
        <lane id=":210_4_0" index="0" disallow="pedestrian" speed="6.42" length="3.67" width="3.20" shape="5.81,-203.89 7.92,-203.31 9.39,-203.47"/>
    </edge>
    <edge id=":210_5" function="internal">
        <lane id=":210_5_0" index="0" disallow="pedestrian" speed="10.57" length="11.04" width="3.20" shape="5.81,-203.89 8.73,-202.40 11.04,-200.70 12.73,-198.80 13.80,-196.70"/>
    </edge>
    <edge id=":210_8" function="internal">
        <lane id=":210_8_0" index="0" disallow="pedestrian" speed="6.42" length="4.42" width="3.20" shape="9.39,-203.47 9.77,-203.51 11.35,-204.48 12.67,-206.23"/>
    </edge>
    <edge id=":210_c0" function="crossing" crossingEdges="-211 211">
        <lane id=":210_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="14.65,-199.12 8.61,-197.01" outlineShape="15.31,-197.23 9.27,-195.13 8.89,-195.92 8.30,-196.68 7.51,-197.42 6.51,-198.13 6.22,-198.30 15.79,-201.63 15.63,-201.25 15.29,-200.09 15.12,-199.03 15.12,-198.08"/>
    </edge>
    <edge id=":210_c1" function="crossing" crossingEdges="226 -226">
        <lane id=":210_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="10.30,-205.25 15.89,-202.15" outlineShape="11.27,-207.00 16.86,-203.90 16.16,-202.52 15.63,-201.25 15.31,-200.18 14.92,-200.40 9.33,-203.51 7.63,-205.01 8.38,-204.94 9.23,-205.09 9.99,-205.49 10.67,-206.12"/>
    </edge>
    <edge id=":210_c2" function="crossing" crossingEdges="-215 215">
        <lane id=":210_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.74,-198.70 8.28,-204.57" outlineShape="3.90,-199.49 6.44,-205.36 6.48,-205.46 6.44,-205.36 7.45,-205.03 8.38,-204.94 9.23,-205.09 9.99,-205.49 10.54,-206.00 10.12,-203.77 7.57,-197.90 7.40,-197.50 6.51,-198.13 5.31,-198.82"/>
    </edge>
    <edge id=":210_w0" function="walkingarea">
        <lane id=":210_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.99" width="4.00" shape="3.90,-199.49 3.11,-197.65 7.38,-194.47 9.27,-195.13 8.89,-195.92 8.30,-196.68 7.51,-197.42 6.51,-198.13 5.31,-198.82"/>
    </edge>
    <edge id=":210_w1" function="walkingarea">
        <lane id=":210_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.95" width="4.00" shape="15.31,-197.23 17.20,-197.89 18.61,-202.93 16.86,-203.90 16.16,-202.52 15.63,-201.25 15.29,-200.09 15.12,-199.03 15.12,-198.08"/>
    </edge>
    <edge id=":210_w2" function="walkingarea">
        <lane id=":210_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.93" width="4.00" shape="11.27,-207.00 9.52,-207.97 7.24,-207.20 6.44,-205.36 7.45,-205.03 8.38,-204.94 9.23,-205.09 9.99,-205.49 10.67,-206.12"/>
    </edge>
    <edge id=":225_0" function="internal">
        <lane id=":225_0_0" index="0" disallow="pedestrian" speed="6.71" length="7.04" width="3.20" shape="51.87,-262.53 50.01,-262.58 48.41,-262.11 47.06,-261.13 45.97,-259.63"/>
    </edge>
    <edge id=":225_1" function="internal">
        <lane id=":225_1_0" index="0" disallow="pedestrian" speed="8.72" length="10.49" width="3.20" shape="51.87,-262.53 49.13,-263.25 46.90,-264.51 45.18,-266.29 43.96,-268.61"/>
    </edge>
    <edge id=":225_2" function="internal">
        <lane id=":225_2_0" index="0" disallow="pedestrian" speed="7.26" length="2.84" width="3.20" shape="46.96,-269.72 47.77,-268.19 48.56,-267.40"/>
    </edge>
    <edge id=":225_3" function="internal">
        <lane id=":225_3_0" index="0" disallow="pedestrian" speed="10.02" length="10.46" width="3.20" shape="46.96,-269.72 47.59,-267.22 47.64,-264.71 47.09,-262.18 45.97,-259.63"/>
    </edge>
    <edge id=":225_6" function="internal">
        <lane id=":225_6_0" index="0" disallow="pedestrian" speed="7.26" length="4.22" width="3.20" shape="48.56,-267.40 48.94,-267.01 50.46,-266.18 52.34,-265.70"/>
    </edge>
    <edge id=":225_4" function="internal">
        <lane id=":225_4_0" index="0" disallow="pedestrian" speed="8.67" length="3.50" width="3.20" shape="43.17,-261.19 44.02,-263.09 44.32,-264.48"/>
    </edge>
    <edge id=":225_5" function="internal">
        <lane id=":225_5_0" index="0" disallow="pedestrian" speed="8.22" length="2.88" width="3.20" shape="43.17,-261.19 44.88,-263.51"/>
    </edge>
    <edge id=":225_7" function="internal">
        <lane id=":225_7_0" index="0" disallow="pedestrian" speed="8.67" length="4.20" width="3.20" shape="44.32,-264.48 44.43,-264.96 44.41,-266.80 43.96,-268.61"/>
    </edge>
    <edge id=":225_8" function="internal">
        <lane id=":225_8_0" index="0" disallow="pedestrian" speed="8.22" length="8.07" width="3.20" shape="44.88,-263.51 46.97,-265.03 49.46,-265.76 52.34,-265.70"/>
    </edge>
    <edge id=":225_c0" function="crossing" crossingEdges="238 -238">
        <lane id=":225_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="50.61,-267.58 49.65,-261.25" outlineShape="52.58,-267.28 51.63,-260.95 50.71,-261.01 49.88,-260.91 49.13,-260.64 48.46,-260.21 47.87,-259.62 47.70,-259.35 47.67,-261.55 48.63,-267.88 48.87,-269.45 49.34,-268.82 49.96,-268.27 50.71,-267.83 51.58,-267.50"/>
    </edge>
    <edge id=":225_c1" function="crossing" crossingEdges="244 -244">
        <lane id=":225_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="43.16,-266.18 49.16,-268.40" outlineShape="42.37,-268.02 48.56,-270.31 48.84,-269.49 49.34,-268.82 49.96,-268.27 50.71,-267.83 51.58,-267.50 52.15,-267.37 42.55,-263.82 42.63,-264.06 42.83,-265.08 42.86,-266.09 42.74,-267.08"/>
    </edge>
    <edge id=":225_c2" function="crossing" crossingEdges="-226 226">
        <lane id=":225_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="48.34,-260.61 42.74,-263.71" outlineShape="47.37,-258.86 41.77,-261.96 42.28,-263.02 42.63,-264.06 42.83,-265.08 42.86,-265.93 43.71,-265.46 49.31,-262.35 51.03,-260.99 50.71,-261.01 49.88,-260.91 49.13,-260.64 48.46,-260.21 47.87,-259.62"/>
    </edge>
    <edge id=":225_w0" function="walkingarea">
        <lane id=":225_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.66" width="4.00" shape="47.37,-258.86 49.12,-257.89 51.33,-258.97 51.63,-260.95 50.71,-261.01 49.88,-260.91 49.13,-260.64 48.46,-260.21 47.87,-259.62"/>
    </edge>
    <edge id=":225_w1" function="walkingarea">
        <lane id=":225_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.84" width="4.00" shape="52.58,-267.28 52.88,-269.26 50.34,-270.97 48.47,-270.27 48.84,-269.49 49.34,-268.82 49.96,-268.27 50.71,-267.83 51.58,-267.50"/>
    </edge>
    <edge id=":225_w2" function="walkingarea">
        <lane id=":225_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.47" width="4.00" shape="42.46,-268.05 40.59,-267.36 40.02,-262.93 41.77,-261.96 42.28,-263.02 42.63,-264.06 42.83,-265.08 42.86,-266.09 42.74,-267.08"/>
    </edge>
    <edge id=":237_0" function="internal">
        <lane id=":237_0_0" index="0" disallow="pedestrian" speed="10.09" length="8.84" width="3.20" shape="172.08,-238.72 170.41,-241.43 168.18,-243.52 165.88,-244.73"/>
    </edge>
    <edge id=":237_1" function="internal">
        <lane id=":237_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.38" width="3.20" shape="172.08,-238.72 170.05,-243.43 169.05,-246.82 168.67,-250.37 168.50,-255.52"/>
    </edge>
    <edge id=":237_2" function="internal">
        <lane id=":237_2_0" index="0" disallow="pedestrian" speed="8.32" length="4.05" width="3.20" shape="172.08,-238.72 171.04,-242.63"/>
    </edge>
    <edge id=":237_12" function="internal">
        <lane id=":237_12_0" index="0" disallow="pedestrian" speed="10.09" length="4.05" width="3.20" shape="165.88,-244.73 165.37,-245.00 162.00,-245.86"/>
    </edge>
    <edge id=":237_13" function="internal">
        <lane id=":237_13_0" index="0" disallow="pedestrian" speed="8.32" length="12.06" width="3.20" shape="171.04,-242.63 171.77,-246.00 174.27,-248.83 178.53,-251.11"/>
    </edge>
    <edge id=":237_3" function="internal">
        <lane id=":237_3_0" index="0" disallow="pedestrian" speed="6.90" length="6.25" width="3.20" shape="179.70,-248.14 176.73,-246.58 174.95,-244.72 174.87,-244.40"/>
    </edge>
    <edge id=":237_4" function="internal">
        <lane id=":237_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.21" width="3.20" shape="179.70,-248.14 174.67,-246.22 171.05,-245.28 167.32,-245.20 162.00,-245.86"/>
    </edge>
    <edge id=":237_5" function="internal">
        <lane id=":237_5_0" index="0" disallow="pedestrian" speed="7.79" length="4.89" width="3.20" shape="179.70,-248.14 174.94,-247.01"/>
    </edge>
    <edge id=":237_14" function="internal">
        <lane id=":237_14_0" index="0" disallow="pedestrian" speed="6.90" length="4.49" width="3.20" shape="174.87,-244.40 174.37,-242.54 174.99,-240.06"/>
    </edge>
    <edge id=":237_15" function="internal">
        <lane id=":237_15_0" index="0" disallow="pedestrian" speed="7.79" length="12.01" width="3.20" shape="174.94,-247.01 171.49,-247.86 169.34,-250.70 168.50,-255.52"/>
    </edge>
    <edge id=":237_6" function="internal">
        <lane id=":237_6_0" index="0" disallow="pedestrian" speed="6.23" length="6.05" width="3.20" shape="171.70,-255.62 172.21,-252.68 173.52,-250.95 174.39,-250.73"/>
    </edge>
    <edge id=":237_7" function="internal">
        <lane id=":237_7_0" index="0" disallow="pedestrian" speed="13.89" length="16.10" width="3.20" shape="171.70,-255.62 171.85,-250.85 172.19,-247.57 173.11,-244.42 174.99,-240.06"/>
    </edge>
    <edge id=":237_8" function="internal">
        <lane id=":237_8_0" index="0" disallow="pedestrian" speed="8.06" length="4.86" width="3.20" shape="171.70,-255.62 171.23,-250.78"/>
    </edge>
    <edge id=":237_16" function="internal">
        <lane id=":237_16_0" index="0" disallow="pedestrian" speed="6.23" length="4.26" width="3.20" shape="174.39,-250.73 175.63,-250.43 178.53,-251.11"/>
    </edge>
    <edge id=":237_17" function="internal">
        <lane id=":237_17_0" index="0" disallow="pedestrian" speed="8.06" length="11.55" width="3.20" shape="171.23,-250.78 169.46,-247.54 166.38,-245.90 162.00,-245.86"/>
    </edge>
    <edge id=":237_9" function="internal">
        <lane id=":237_9_0" index="0" disallow="pedestrian" speed="6.58" length="6.40" width="3.20" shape="162.48,-249.03 165.20,-249.08 167.11,-250.18 167.79,-251.49"/>
    </edge>
    <edge id=":237_10" function="internal">
        <lane id=":237_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.52" width="3.20" shape="162.48,-249.03 167.31,-248.43 170.68,-248.51 173.97,-249.37 178.53,-251.11"/>
    </edge>
    <edge id=":237_11" function="internal">
        <lane id=":237_11_0" index="0" disallow="pedestrian" speed="11.22" length="4.67" width="3.20" shape="162.48,-249.03 166.64,-247.95 166.98,-247.78"/>
    </edge>
    <edge id=":237_18" function="internal">
        <lane id=":237_18_0" index="0" disallow="pedestrian" speed="6.58" length="4.14" width="3.20" shape="167.79,-251.49 168.21,-252.32 168.50,-255.52"/>
    </edge>
    <edge id=":237_19" function="internal">
        <lane id=":237_19_0" index="0" disallow="pedestrian" speed="11.22" length="11.39" width="3.20" shape="166.98,-247.78 170.12,-246.10 172.90,-243.47 174.99,-240.06"/>
    </edge>
    <edge id=":237_c0" function="crossing" crossingEdges="254 -254">
        <lane id=":237_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="175.61,-242.54 169.79,-239.87" outlineShape="176.44,-240.72 170.63,-238.05 169.71,-239.68 168.57,-241.08 168.24,-241.36 168.96,-241.69 174.77,-244.36 177.12,-244.72 176.54,-244.08 176.11,-243.05 176.07,-241.93"/>
    </edge>
    <edge id=":237_c1" function="crossing" crossingEdges="276 -276">
        <lane id=":237_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="176.09,-251.88 178.42,-245.92" outlineShape="177.91,-252.70 180.28,-246.65 178.63,-245.88 177.39,-245.02 176.86,-244.43 176.56,-245.19 174.23,-251.15 173.88,-253.18 174.54,-252.49 175.43,-252.16 176.57,-252.20 177.95,-252.60"/>
    </edge>
    <edge id=":237_c2" function="crossing" crossingEdges="286 -286">
        <lane id=":237_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.96,-253.46 173.36,-253.67" outlineShape="166.90,-255.46 173.29,-255.67 173.47,-254.24 173.88,-253.18 174.54,-252.49 175.43,-252.16 173.42,-251.67 167.03,-251.47 165.86,-251.43 165.94,-251.49 166.51,-252.47 166.83,-253.80"/>
    </edge>
    <edge id=":237_c3" function="crossing" crossingEdges="-238 238">
        <lane id=":237_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="163.74,-243.98 164.70,-250.31" outlineShape="161.77,-244.28 162.72,-250.61 162.74,-250.71 162.72,-250.61 164.05,-250.56 165.12,-250.85 165.94,-251.49 166.42,-252.31 166.68,-250.01 165.72,-243.68 165.64,-243.14 163.80,-243.84"/>
    </edge>
    <edge id=":237_w0" function="walkingarea">
        <lane id=":237_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.54" width="4.00" shape="161.77,-244.28 161.47,-242.30 168.81,-237.22 170.63,-238.05 169.71,-239.68 168.57,-241.08 167.21,-242.24 165.62,-243.15 163.80,-243.84"/>
    </edge>
    <edge id=":237_w1" function="walkingarea">
        <lane id=":237_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.22" width="4.00" shape="176.44,-240.72 178.26,-241.56 181.01,-244.78 180.28,-246.65 178.63,-245.88 177.39,-245.02 176.54,-244.08 176.11,-243.05 176.07,-241.93"/>
    </edge>
    <edge id=":237_w2" function="walkingarea">
        <lane id=":237_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="177.95,-252.60 177.22,-254.47 175.29,-255.74 173.29,-255.67 173.47,-254.24 173.88,-253.18 174.54,-252.49 175.43,-252.16 176.57,-252.20"/>
    </edge>
    <edge id=":237_w3" function="walkingarea">
        <lane id=":237_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="166.90,-255.46 164.90,-255.40 163.02,-252.59 162.72,-250.61 164.05,-250.56 165.12,-250.85 165.94,-251.49 166.51,-252.47 166.83,-253.80"/>
    </edge>
    <edge id=":243_0" function="internal">
        <lane id=":243_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.05" width="3.20" shape="5.69,-372.04 4.30,-375.97 3.33,-378.67 2.08,-381.24 -0.12,-384.76"/>
    </edge>
    <edge id=":243_1" function="internal">
        <lane id=":243_1_0" index="0" disallow="pedestrian" speed="7.79" length="5.09" width="3.20" shape="5.69,-372.04 4.60,-377.01"/>
    </edge>
    <edge id=":243_6" function="internal">
        <lane id=":243_6_0" index="0" disallow="pedestrian" speed="7.79" length="12.31" width="3.20" shape="4.60,-377.01 5.56,-380.49 8.57,-382.48 13.63,-382.99"/>
    </edge>
    <edge id=":243_2" function="internal">
        <lane id=":243_2_0" index="0" disallow="pedestrian" speed="6.21" length="10.56" width="3.20" shape="13.51,-379.79 10.44,-379.48 8.61,-378.27 8.03,-376.16 8.69,-373.15"/>
    </edge>
    <edge id=":243_3" function="internal">
        <lane id=":243_3_0" index="0" disallow="pedestrian" speed="11.19" length="14.98" width="3.20" shape="13.51,-379.79 8.68,-380.26 4.80,-381.24 1.87,-382.74 -0.12,-384.76"/>
    </edge>
    <edge id=":243_4" function="internal">
        <lane id=":243_4_0" index="0" disallow="pedestrian" speed="10.05" length="7.91" width="3.20" shape="2.54,-386.53 4.03,-385.11 6.38,-384.05 9.58,-383.34"/>
    </edge>
    <edge id=":243_5" function="internal">
        <lane id=":243_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.79" width="3.20" shape="2.54,-386.53 4.86,-382.83 6.19,-380.13 7.22,-377.29 8.69,-373.15"/>
    </edge>
    <edge id=":243_7" function="internal">
        <lane id=":243_7_0" index="0" disallow="pedestrian" speed="10.05" length="4.07" width="3.20" shape="9.58,-383.34 13.63,-382.99"/>
    </edge>
    <edge id=":243_c0" function="crossing" crossingEdges="-244 244">
        <lane id=":243_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.49,-375.58 3.49,-373.36" outlineShape="10.28,-373.74 4.09,-371.45 3.21,-374.22 2.86,-375.25 8.80,-377.45 10.87,-377.78 10.14,-377.17 9.78,-376.28 9.80,-375.13"/>
    </edge>
    <edge id=":243_c1" function="crossing" crossingEdges="288 -288">
        <lane id=":243_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.70,-384.67 11.45,-378.27" outlineShape="13.69,-384.59 13.45,-378.19 11.97,-378.12 10.87,-377.78 10.14,-377.17 9.78,-376.28 9.45,-378.35 9.70,-384.74 9.70,-384.95 11.16,-384.75"/>
    </edge>
    <edge id=":243_c2" function="crossing" crossingEdges="294 -294">
        <lane id=":243_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-0.35,-382.21 4.98,-385.75" outlineShape="-1.45,-383.87 3.87,-387.42 4.61,-386.64 5.71,-385.99 7.16,-385.45 7.89,-385.29 0.65,-380.47 0.11,-381.43"/>
    </edge>
    <edge id=":243_w0" function="walkingarea">
        <lane id=":243_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.44" width="4.00" shape="-1.45,-383.87 -3.12,-382.76 2.31,-370.79 4.19,-371.48 3.21,-374.22 2.51,-376.27 1.90,-377.94 1.16,-379.56 0.11,-381.43"/>
    </edge>
    <edge id=":243_w1" function="walkingarea">
        <lane id=":243_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="10.19,-373.70 12.06,-374.40 13.37,-376.19 13.45,-378.19 11.97,-378.12 10.87,-377.78 10.14,-377.17 9.78,-376.28 9.80,-375.13"/>
    </edge>
    <edge id=":243_w2" function="walkingarea">
        <lane id=":243_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.18" width="4.00" shape="13.69,-384.59 13.77,-386.59 5.54,-388.53 3.87,-387.42 4.61,-386.64 5.71,-385.99 7.16,-385.45 8.98,-385.04 11.16,-384.75"/>
    </edge>
    <edge id=":253_0" function="internal">
        <lane id=":253_0_0" index="0" disallow="pedestrian" speed="9.50" length="8.78" width="3.20" shape="223.92,-145.28 221.47,-143.96 219.52,-141.84 218.15,-139.05"/>
    </edge>
    <edge id=":253_1" function="internal">
        <lane id=":253_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.26" width="3.20" shape="223.92,-145.28 219.34,-143.79 216.15,-142.93 212.90,-142.28 208.15,-141.44"/>
    </edge>
    <edge id=":253_2" function="internal">
        <lane id=":253_2_0" index="0" disallow="pedestrian" speed="8.60" length="3.67" width="3.20" shape="223.92,-145.28 220.30,-144.72"/>
    </edge>
    <edge id=":253_12" function="internal">
        <lane id=":253_12_0" index="0" disallow="pedestrian" speed="9.50" length="4.02" width="3.20" shape="218.15,-139.05 218.08,-138.91 217.13,-135.16"/>
    </edge>
    <edge id=":253_13" function="internal">
        <lane id=":253_13_0" index="0" disallow="pedestrian" speed="8.60" length="11.52" width="3.20" shape="220.30,-144.72 217.10,-145.65 214.33,-148.05 211.99,-151.92"/>
    </edge>
    <edge id=":253_3" function="internal">
        <lane id=":253_3_0" index="0" disallow="pedestrian" speed="7.22" length="5.96" width="3.20" shape="214.90,-153.26 216.54,-150.47 218.42,-148.71 218.57,-148.67"/>
    </edge>
    <edge id=":253_4" function="internal">
        <lane id=":253_4_0" index="0" disallow="pedestrian" speed="13.89" length="18.72" width="3.20" shape="214.90,-153.26 217.07,-148.20 218.01,-144.48 217.95,-140.62 217.13,-135.16"/>
    </edge>
    <edge id=":253_5" function="internal">
        <lane id=":253_5_0" index="0" disallow="pedestrian" speed="7.93" length="4.59" width="3.20" shape="214.90,-153.26 216.17,-148.85"/>
    </edge>
    <edge id=":253_14" function="internal">
        <lane id=":253_14_0" index="0" disallow="pedestrian" speed="7.22" length="4.47" width="3.20" shape="218.57,-148.67 220.54,-147.99 222.90,-148.31"/>
    </edge>
    <edge id=":253_15" function="internal">
        <lane id=":253_15_0" index="0" disallow="pedestrian" speed="7.93" length="12.03" width="3.20" shape="216.17,-148.85 215.47,-145.40 212.79,-142.94 208.15,-141.44"/>
    </edge>
    <edge id=":253_6" function="internal">
        <lane id=":253_6_0" index="0" disallow="pedestrian" speed="6.42" length="6.10" width="3.20" shape="207.58,-144.59 210.56,-145.53 212.28,-147.07 212.43,-147.72"/>
    </edge>
    <edge id=":253_7" function="internal">
        <lane id=":253_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.79" width="3.20" shape="207.58,-144.59 212.20,-145.41 215.35,-146.03 218.45,-146.87 222.90,-148.31"/>
    </edge>
    <edge id=":253_8" function="internal">
        <lane id=":253_8_0" index="0" disallow="pedestrian" speed="7.79" length="4.79" width="3.20" shape="207.58,-144.59 212.37,-144.77"/>
    </edge>
    <edge id=":253_16" function="internal">
        <lane id=":253_16_0" index="0" disallow="pedestrian" speed="6.42" length="4.35" width="3.20" shape="212.43,-147.72 212.76,-149.20 211.99,-151.92"/>
    </edge>
    <edge id=":253_17" function="internal">
        <lane id=":253_17_0" index="0" disallow="pedestrian" speed="7.79" length="12.12" width="3.20" shape="212.37,-144.77 212.48,-144.77 215.70,-143.26 217.25,-140.06 217.13,-135.16"/>
    </edge>
    <edge id=":253_9" function="internal">
        <lane id=":253_9_0" index="0" disallow="pedestrian" speed="6.23" length="6.06" width="3.20" shape="213.98,-135.69 214.05,-138.67 213.10,-140.63 212.29,-141.01"/>
    </edge>
    <edge id=":253_10" function="internal">
        <lane id=":253_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.79" width="3.20" shape="213.98,-135.69 214.71,-140.58 214.77,-144.04 213.93,-147.39 211.99,-151.92"/>
    </edge>
    <edge id=":253_11" function="internal">
        <lane id=":253_11_0" index="0" disallow="pedestrian" speed="10.65" length="5.34" width="3.20" shape="213.98,-135.69 215.17,-140.30 215.43,-140.81"/>
    </edge>
    <edge id=":253_18" function="internal">
        <lane id=":253_18_0" index="0" disallow="pedestrian" speed="6.23" length="4.26" width="3.20" shape="212.29,-141.01 211.14,-141.55 208.15,-141.44"/>
    </edge>
    <edge id=":253_19" function="internal">
        <lane id=":253_19_0" index="0" disallow="pedestrian" speed="10.65" length="10.93" width="3.20" shape="215.43,-140.81 217.06,-143.94 219.63,-146.61 222.90,-148.31"/>
    </edge>
    <edge id=":253_c0" function="crossing" crossingEdges="410 -410">
        <lane id=":253_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="220.50,-149.19 222.54,-143.12" outlineShape="222.36,-149.92 224.43,-143.76 223.02,-143.09 221.80,-142.10 221.07,-141.20 217.44,-152.02 218.11,-151.11 219.09,-150.25 220.12,-149.75 221.23,-149.61"/>
    </edge>
    <edge id=":253_c1" function="crossing" crossingEdges="-254 254">
        <lane id=":253_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="211.38,-149.44 217.19,-152.11" outlineShape="210.54,-151.25 216.36,-153.93 217.20,-152.34 218.11,-151.11 218.69,-150.60 218.03,-150.29 212.21,-147.62 209.99,-147.18 210.69,-147.90 211.03,-148.84 210.98,-149.96"/>
    </edge>
    <edge id=":253_c2" function="crossing" crossingEdges="440 -440">
        <lane id=":253_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="210.40,-140.22 209.27,-146.52" outlineShape="208.43,-139.86 207.30,-146.16 208.82,-146.56 209.95,-147.14 210.69,-147.90 210.93,-148.57 211.24,-146.87 212.37,-140.57 212.31,-138.50 211.80,-139.31 210.99,-139.81 209.86,-139.99"/>
    </edge>
    <edge id=":253_c3" function="crossing" crossingEdges="404 -404">
        <lane id=":253_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="219.04,-136.87 212.73,-137.92" outlineShape="218.71,-134.90 212.40,-135.95 212.30,-135.97 212.40,-135.95 212.51,-137.38 212.31,-138.50 211.80,-139.31 210.99,-139.81 213.05,-139.90 219.37,-138.85 219.76,-138.78 219.21,-137.19"/>
    </edge>
    <edge id=":253_w0" function="walkingarea">
        <lane id=":253_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.37" width="4.00" shape="218.71,-134.90 220.69,-134.57 225.07,-141.86 224.43,-143.76 223.02,-143.09 221.80,-142.10 220.75,-140.79 219.89,-139.15 219.21,-137.19"/>
    </edge>
    <edge id=":253_w1" function="walkingarea">
        <lane id=":253_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.34" width="4.00" shape="222.40,-149.83 221.76,-151.72 218.17,-154.76 216.36,-153.93 217.20,-152.34 218.11,-151.11 219.09,-150.25 220.12,-149.75 221.23,-149.61"/>
    </edge>
    <edge id=":253_w2" function="walkingarea">
        <lane id=":253_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.62" width="4.00" shape="210.54,-151.25 208.72,-150.42 206.95,-148.13 207.30,-146.16 208.82,-146.56 209.95,-147.14 210.69,-147.90 211.03,-148.84 210.98,-149.96"/>
    </edge>
    <edge id=":253_w3" function="walkingarea">
        <lane id=":253_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="208.43,-139.86 208.79,-137.90 210.43,-136.28 212.40,-135.95 212.51,-137.38 212.31,-138.50 211.80,-139.31 210.99,-139.81 209.86,-139.99"/>
    </edge>
    <edge id=":275_w0" function="walkingarea">
        <lane id=":275_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="252.18,-274.81 252.91,-272.95 249.11,-282.63 249.84,-280.77"/>
    </edge>
    <edge id=":285_w0" function="walkingarea">
        <lane id=":285_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="170.33,-346.96 172.33,-347.03 161.93,-346.69 163.93,-346.76"/>
    </edge>
    <edge id=":287_0" function="internal">
        <lane id=":287_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.97" width="3.20" shape="137.84,-372.67 134.21,-373.94 131.68,-374.74 129.09,-375.20 125.26,-375.45"/>
    </edge>
    <edge id=":287_1" function="internal">
        <lane id=":287_1_0" index="0" disallow="pedestrian" speed="7.85" length="4.41" width="3.20" shape="137.84,-372.67 133.90,-374.66"/>
    </edge>
    <edge id=":287_6" function="internal">
        <lane id=":287_6_0" index="0" disallow="pedestrian" speed="7.85" length="11.23" width="3.20" shape="133.90,-374.66 131.82,-377.36 131.60,-380.76 133.22,-384.87"/>
    </edge>
    <edge id=":287_2" function="internal">
        <lane id=":287_2_0" index="0" disallow="pedestrian" speed="6.32" length="9.72" width="3.20" shape="136.00,-383.27 134.99,-380.73 135.13,-378.61 136.42,-376.94 138.87,-375.70"/>
    </edge>
    <edge id=":287_3" function="internal">
        <lane id=":287_3_0" index="0" disallow="pedestrian" speed="9.86" length="13.96" width="3.20" shape="136.00,-383.27 133.59,-379.76 131.00,-377.29 128.23,-375.85 125.26,-375.45"/>
    </edge>
    <edge id=":287_4" function="internal">
        <lane id=":287_4_0" index="0" disallow="pedestrian" speed="8.61" length="6.45" width="3.20" shape="125.39,-378.65 127.44,-378.98 129.43,-380.12 130.88,-381.60"/>
    </edge>
    <edge id=":287_5" function="internal">
        <lane id=":287_5_0" index="0" disallow="pedestrian" speed="13.89" length="13.89" width="3.20" shape="125.39,-378.65 129.48,-378.39 132.26,-377.90 134.97,-377.05 138.87,-375.70"/>
    </edge>
    <edge id=":287_7" function="internal">
        <lane id=":287_7_0" index="0" disallow="pedestrian" speed="8.61" length="4.03" width="3.20" shape="130.88,-381.60 131.36,-382.08 133.22,-384.87"/>
    </edge>
    <edge id=":287_c0" function="crossing" crossingEdges="464 -464">
        <lane id=":287_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.49,-377.85 135.43,-371.79" outlineShape="139.38,-377.21 137.33,-371.15 137.30,-371.06 134.82,-372.02 133.55,-372.47 135.59,-378.49 136.65,-380.31 136.63,-380.18 136.78,-379.24 137.29,-378.43 138.16,-377.75"/>
    </edge>
    <edge id=":287_c1" function="crossing" crossingEdges="444 -444">
        <lane id=":287_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="130.84,-383.93 136.39,-380.74" outlineShape="131.84,-385.66 137.39,-382.48 136.83,-381.26 136.63,-380.18 136.78,-379.24 137.29,-378.43 137.39,-378.35 135.40,-379.01 129.85,-382.19 129.50,-382.39 129.71,-382.60 130.78,-383.97"/>
    </edge>
    <edge id=":287_c2" function="crossing" crossingEdges="-288 288">
        <lane id=":287_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="127.20,-373.77 127.45,-380.17" outlineShape="125.20,-373.75 125.45,-380.25 126.52,-380.36 127.59,-380.79 128.65,-381.54 129.54,-382.42 129.19,-373.56 127.85,-373.71"/>
    </edge>
    <edge id=":287_w0" function="walkingarea">
        <lane id=":287_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.64" width="4.00" shape="125.20,-373.85 125.12,-371.85 136.69,-369.26 137.33,-371.15 134.82,-372.02 132.95,-372.68 131.39,-373.16 129.80,-373.49 127.85,-373.71"/>
    </edge>
    <edge id=":287_w1" function="walkingarea">
        <lane id=":287_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="139.38,-377.21 140.02,-379.11 139.12,-381.48 137.39,-382.48 136.83,-381.26 136.63,-380.18 136.78,-379.24 137.29,-378.43 138.16,-377.75"/>
    </edge>
    <edge id=":287_w2" function="walkingarea">
        <lane id=":287_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.97" width="4.00" shape="131.84,-385.66 130.10,-386.66 125.53,-382.25 125.45,-380.25 126.52,-380.36 127.59,-380.79 128.65,-381.54 129.71,-382.60 130.78,-383.97"/>
    </edge>
    <edge id=":293_w0" function="walkingarea">
        <lane id=":293_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-45.24,-461.12 -43.57,-462.23 -52.23,-456.47 -50.56,-457.58"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-83.76,30.68 -84.51,28.82 -80.59,38.46 -81.34,36.60"/>
    </edge>
    <edge id=":403_w0" function="walkingarea">
        <lane id=":403_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="201.43,-69.85 199.46,-70.18 209.72,-68.48 207.75,-68.81"/>
    </edge>
    <edge id=":409_w0" function="walkingarea">
        <lane id=":409_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="295.66,-167.68 296.30,-165.78 292.98,-175.64 293.62,-173.74"/>
    </edge>
    <edge id=":439_w0" function="walkingarea">
        <lane id=":439_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="129.99,-132.29 129.64,-134.26 131.48,-124.02 131.13,-125.99"/>
    </edge>
    <edge id=":443_w0" function="walkingarea">
        <lane id=":443_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="181.95,-460.16 183.68,-459.16 174.66,-464.34 176.39,-463.34"/>
    </edge>
    <edge id=":463_w0" function="walkingarea">
        <lane id=":463_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="238.28,-336.97 237.64,-335.07 240.98,-344.93 240.34,-343.03"/>
    </edge>
    <edge id=":570_w0" function="walkingarea">
        <lane id=":570_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-210.39,-281.67 -208.39,-281.80 -218.77,-281.10 -216.77,-281.23"/>
    </edge>
    <edge id=":70_0" function="internal">
        <lane id=":70_0_0" index="0" disallow="pedestrian" speed="11.36" length="2.56" width="3.20" shape="-68.74,-65.02 -69.28,-65.55 -69.61,-65.95 -69.88,-66.41 -70.19,-67.10"/>
    </edge>
    <edge id=":70_1" function="internal">
        <lane id=":70_1_0" index="0" disallow="pedestrian" speed="8.39" length="1.36" width="3.20" shape="-67.27,-68.40 -67.11,-68.04 -66.97,-67.80 -66.79,-67.59 -66.51,-67.30"/>
    </edge>
    <edge id=":70_c0" function="crossing" crossingEdges="-71 71">
        <lane id=":70_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-66.82,-69.85 -71.29,-65.27" outlineShape="-65.39,-68.45 -69.86,-63.87 -73.44,-65.55 -73.14,-64.87 -72.86,-64.31 -72.59,-63.88 -72.28,-63.48 -71.85,-63.03 -71.26,-62.44 -69.93,-63.80 -72.72,-66.67 -68.25,-71.25 -65.32,-69.28 -65.81,-69.06 -65.75,-68.91 -65.69,-68.81 -65.58,-68.65 -65.50,-68.56"/>
    </edge>
    <edge id=":70_w0" function="walkingarea">
        <lane id=":70_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.41" width="4.00" shape="-71.65,-66.44 -73.48,-65.62 -73.14,-64.87 -72.86,-64.31 -72.59,-63.88 -72.28,-63.48 -71.85,-63.03 -71.26,-62.44 -69.86,-63.87 -70.34,-64.34 -70.68,-64.71 -70.94,-65.03 -71.15,-65.38 -71.38,-65.83"/>
    </edge>
    <edge id=":70_w1" function="walkingarea">
        <lane id=":70_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.52" width="4.00" shape="-65.39,-68.45 -63.99,-69.88 -65.81,-69.06 -65.75,-68.91 -65.69,-68.81 -65.64,-68.72 -65.58,-68.65 -65.50,-68.56"/>
    </edge>
    <edge id=":87_0" function="internal">
        <lane id=":87_0_0" index="0" disallow="pedestrian" speed="6.19" length="6.60" width="3.20" shape="-106.24,-147.49 -107.93,-150.20 -109.86,-151.30 -111.01,-151.02"/>
    </edge>
    <edge id=":87_1" function="internal">
        <lane id=":87_1_0" index="0" disallow="pedestrian" speed="13.62" length="13.32" width="3.20" shape="-106.24,-147.49 -108.47,-151.51 -111.22,-154.82 -114.50,-157.43 -114.70,-157.53"/>
    </edge>
    <edge id=":87_2" function="internal">
        <lane id=":87_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.08" width="3.20" shape="-106.24,-147.49 -108.59,-153.15 -109.62,-157.43 -109.46,-161.84 -108.25,-167.85"/>
    </edge>
    <edge id=":87_3" function="internal">
        <lane id=":87_3_0" index="0" disallow="pedestrian" speed="8.49" length="14.53" width="3.20" shape="-106.24,-147.49 -107.68,-152.53 -107.01,-156.52 -104.23,-159.44 -103.11,-159.87"/>
    </edge>
    <edge id=":87_20" function="internal">
        <lane id=":87_20_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" width="3.20" shape="-111.01,-151.02 -112.01,-150.77 -114.38,-148.63"/>
    </edge>
    <edge id=":87_21" function="internal">
        <lane id=":87_21_0" index="0" disallow="pedestrian" speed="13.62" length="4.02" width="3.20" shape="-114.70,-157.53 -118.30,-159.32"/>
    </edge>
    <edge id=":87_22" function="internal">
        <lane id=":87_22_0" index="0" disallow="pedestrian" speed="8.49" length="4.04" width="3.20" shape="-103.11,-159.87 -99.33,-161.31"/>
    </edge>
    <edge id=":87_4" function="internal">
        <lane id=":87_4_0" index="0" disallow="pedestrian" speed="7.09" length="8.48" width="3.20" shape="-98.64,-158.18 -101.96,-156.92 -103.85,-154.93 -104.21,-152.78"/>
    </edge>
    <edge id=":87_5" function="internal">
        <lane id=":87_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.99" width="3.20" shape="-98.64,-158.18 -104.05,-156.83 -107.65,-155.29 -110.68,-152.81 -111.73,-151.63"/>
    </edge>
    <edge id=":87_6" function="internal">
        <lane id=":87_6_0" index="0" disallow="pedestrian" speed="13.89" length="20.20" width="3.20" shape="-98.64,-158.18 -104.47,-156.97 -108.62,-156.64 -112.69,-157.37 -118.30,-159.32"/>
    </edge>
    <edge id=":87_7" function="internal">
        <lane id=":87_7_0" index="0" disallow="pedestrian" speed="7.78" length="5.30" width="3.20" shape="-98.64,-158.18 -103.91,-157.74"/>
    </edge>
    <edge id=":87_23" function="internal">
        <lane id=":87_23_0" index="0" disallow="pedestrian" speed="7.09" length="4.13" width="3.20" shape="-104.21,-152.78 -104.30,-152.23 -103.32,-148.80"/>
    </edge>
    <edge id=":87_24" function="internal">
        <lane id=":87_24_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-111.73,-151.63 -114.38,-148.63"/>
    </edge>
    <edge id=":87_25" function="internal">
        <lane id=":87_25_0" index="0" disallow="pedestrian" speed="7.78" length="12.63" width="3.20" shape="-103.91,-157.74 -107.28,-159.21 -108.72,-162.58 -108.25,-167.85"/>
    </edge>
    <edge id=":87_8" function="internal">
        <lane id=":87_8_0" index="0" disallow="pedestrian" speed="6.19" length="6.58" width="3.20" shape="-105.14,-167.14 -105.42,-163.96 -104.54,-161.92 -103.47,-161.45"/>
    </edge>
    <edge id=":87_9" function="internal">
        <lane id=":87_9_0" index="0" disallow="pedestrian" speed="13.89" length="15.00" width="3.20" shape="-105.14,-167.14 -106.25,-161.66 -106.41,-157.75 -105.48,-153.95 -104.87,-152.48"/>
    </edge>
    <edge id=":87_10" function="internal">
        <lane id=":87_10_0" index="0" disallow="pedestrian" speed="13.89" length="21.02" width="3.20" shape="-105.14,-167.14 -106.61,-161.21 -108.18,-157.09 -110.53,-153.38 -114.38,-148.63"/>
    </edge>
    <edge id=":87_11" function="internal">
        <lane id=":87_11_0" index="0" disallow="pedestrian" speed="8.25" length="5.13" width="3.20" shape="-105.14,-167.14 -107.00,-163.56 -107.83,-162.85"/>
    </edge>
    <edge id=":87_26" function="internal">
        <lane id=":87_26_0" index="0" disallow="pedestrian" speed="6.19" length="4.23" width="3.20" shape="-103.47,-161.45 -102.52,-161.04 -99.33,-161.31"/>
    </edge>
    <edge id=":87_27" function="internal">
        <lane id=":87_27_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-104.87,-152.48 -103.32,-148.80"/>
    </edge>
    <edge id=":87_28" function="internal">
        <lane id=":87_28_0" index="0" disallow="pedestrian" speed="8.25" length="11.58" width="3.20" shape="-107.83,-162.85 -110.35,-160.69 -114.39,-159.08 -118.30,-159.32"/>
    </edge>
    <edge id=":87_12" function="internal">
        <lane id=":87_12_0" index="0" disallow="pedestrian" speed="7.17" length="8.28" width="3.20" shape="-117.17,-162.31 -113.97,-161.66 -111.42,-162.37 -109.82,-164.10"/>
    </edge>
    <edge id=":87_13" function="internal">
        <lane id=":87_13_0" index="0" disallow="pedestrian" speed="13.89" length="18.32" width="3.20" shape="-117.17,-162.31 -112.09,-160.55 -108.39,-159.90 -104.62,-160.20 -99.33,-161.31"/>
    </edge>
    <edge id=":87_14" function="internal">
        <lane id=":87_14_0" index="0" disallow="pedestrian" speed="13.89" length="5.11" width="3.20" shape="-117.17,-162.31 -112.79,-160.14 -112.62,-160.00"/>
    </edge>
    <edge id=":87_15" function="internal">
        <lane id=":87_15_0" index="0" disallow="pedestrian" speed="7.94" length="4.01" width="3.20" shape="-117.17,-162.31 -113.68,-160.34"/>
    </edge>
    <edge id=":87_29" function="internal">
        <lane id=":87_29_0" index="0" disallow="pedestrian" speed="7.17" length="4.09" width="3.20" shape="-109.82,-164.10 -109.52,-164.43 -108.25,-167.85"/>
    </edge>
    <edge id=":87_30" function="internal">
        <lane id=":87_30_0" index="0" disallow="pedestrian" speed="13.89" length="14.75" width="3.20" shape="-112.62,-160.00 -109.02,-157.16 -105.86,-153.38 -103.32,-148.80"/>
    </edge>
    <edge id=":87_31" function="internal">
        <lane id=":87_31_0" index="0" disallow="pedestrian" speed="7.94" length="13.55" width="3.20" shape="-113.68,-160.34 -112.92,-159.92 -111.04,-156.84 -111.52,-153.08 -114.38,-148.63"/>
    </edge>
    <edge id=":87_16" function="internal">
        <lane id=":87_16_0" index="0" disallow="pedestrian" speed="6.41" length="6.63" width="3.20" shape="-116.83,-150.70 -114.98,-153.53 -114.61,-155.91 -115.04,-156.64"/>
    </edge>
    <edge id=":87_17" function="internal">
        <lane id=":87_17_0" index="0" disallow="pedestrian" speed="13.89" length="19.51" width="3.20" shape="-116.83,-150.70 -113.18,-155.15 -111.02,-158.52 -109.63,-162.26 -108.25,-167.85"/>
    </edge>
    <edge id=":87_18" function="internal">
        <lane id=":87_18_0" index="0" disallow="pedestrian" speed="13.89" length="7.34" width="3.20" shape="-116.83,-150.70 -112.74,-155.27 -111.81,-156.03"/>
    </edge>
    <edge id=":87_19" function="internal">
        <lane id=":87_19_0" index="0" disallow="pedestrian" speed="7.79" length="4.59" width="3.20" shape="-116.83,-150.70 -113.42,-153.77"/>
    </edge>
    <edge id=":87_32" function="internal">
        <lane id=":87_32_0" index="0" disallow="pedestrian" speed="6.41" length="4.35" width="3.20" shape="-115.04,-156.64 -115.72,-157.84 -118.30,-159.32"/>
    </edge>
    <edge id=":87_33" function="internal">
        <lane id=":87_33_0" index="0" disallow="pedestrian" speed="13.89" length="13.74" width="3.20" shape="-111.81,-156.03 -109.32,-158.05 -105.28,-159.80 -99.33,-161.31"/>
    </edge>
    <edge id=":87_34" function="internal">
        <lane id=":87_34_0" index="0" disallow="pedestrian" speed="7.79" length="13.37" width="3.20" shape="-113.42,-153.77 -112.88,-154.25 -109.32,-155.12 -106.13,-153.30 -103.32,-148.80"/>
    </edge>
    <edge id=":87_c0" function="crossing" crossingEdges="-88 88">
        <lane id=":87_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-102.68,-151.27 -108.52,-148.66" outlineShape="-101.86,-149.45 -107.79,-146.79 -108.44,-148.17 -109.25,-149.02 -110.12,-149.39 -111.07,-149.27 -109.34,-150.48 -103.50,-153.10 -102.41,-153.59 -102.62,-152.82 -102.48,-151.26"/>
    </edge>
    <edge id=":87_c1" function="crossing" crossingEdges="96 -96">
        <lane id=":87_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-101.64,-162.43 -100.24,-156.19" outlineShape="-99.68,-162.87 -98.29,-156.62 -98.26,-156.53 -98.29,-156.62 -100.10,-156.04 -101.43,-155.21 -101.93,-154.57 -102.19,-155.75 -103.59,-162.00 -103.66,-164.11 -103.18,-163.28 -102.36,-162.80 -101.19,-162.66"/>
    </edge>
    <edge id=":87_c2" function="crossing" crossingEdges="114 -114">
        <lane id=":87_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-110.26,-166.26 -104.02,-164.83" outlineShape="-109.81,-168.21 -103.58,-166.78 -103.79,-165.27 -103.66,-164.11 -103.18,-163.28 -102.36,-162.80 -104.47,-162.88 -110.71,-164.31 -111.60,-164.51 -111.22,-164.87 -110.41,-166.31"/>
    </edge>
    <edge id=":87_c3" function="crossing" crossingEdges="94 -94">
        <lane id=":87_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-117.00,-157.11 -114.74,-163.10" outlineShape="-118.87,-157.82 -116.61,-163.81 -114.94,-163.37 -113.49,-163.40 -112.31,-163.88 -112.87,-162.40 -115.12,-156.41 -116.48,-154.59 -116.40,-155.44 -116.77,-156.39 -117.59,-157.18"/>
    </edge>
    <edge id=":87_c4" function="crossing" crossingEdges="204 -204">
        <lane id=":87_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-111.87,-149.13 -116.76,-153.26" outlineShape="-113.16,-147.60 -118.05,-151.73 -117.04,-153.12 -116.50,-154.36 -116.40,-155.44 -116.48,-155.64 -115.47,-154.79 -110.58,-150.66 -109.25,-149.02 -110.12,-149.39 -111.07,-149.27 -112.08,-148.68"/>
    </edge>
    <edge id=":87_w0" function="walkingarea">
        <lane id=":87_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="-113.16,-147.60 -111.63,-146.31 -109.52,-146.01 -107.70,-146.83 -108.44,-148.17 -109.25,-149.02 -110.12,-149.39 -111.07,-149.27 -112.08,-148.68"/>
    </edge>
    <edge id=":87_w1" function="walkingarea">
        <lane id=":87_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.86" width="4.00" shape="-101.86,-149.45 -100.03,-150.27 -97.85,-154.67 -98.29,-156.62 -100.10,-156.04 -101.43,-155.21 -102.26,-154.14 -102.62,-152.82 -102.48,-151.26"/>
    </edge>
    <edge id=":87_w2" function="walkingarea">
        <lane id=":87_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="-99.68,-162.87 -100.12,-164.82 -101.63,-166.33 -103.58,-166.78 -103.79,-165.27 -103.66,-164.11 -103.18,-163.28 -102.36,-162.80 -101.19,-162.66"/>
    </edge>
    <edge id=":87_w3" function="walkingarea">
        <lane id=":87_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.89" width="4.00" shape="-109.81,-168.21 -111.76,-168.65 -115.90,-165.68 -116.61,-163.81 -114.94,-163.37 -113.49,-163.40 -112.25,-163.90 -111.22,-164.87 -110.41,-166.31"/>
    </edge>
    <edge id=":87_w4" function="walkingarea">
        <lane id=":87_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.72" width="4.00" shape="-118.87,-157.82 -119.57,-155.95 -119.58,-153.02 -118.05,-151.73 -117.04,-153.12 -116.50,-154.36 -116.40,-155.44 -116.77,-156.39 -117.59,-157.18"/>
    </edge>
    <edge id=":93_0" function="internal">
        <lane id=":93_0_0" index="0" disallow="pedestrian" speed="7.29" length="7.81" width="3.20" shape="-205.18,-192.09 -206.98,-193.04 -208.32,-194.34 -209.18,-195.99 -209.56,-198.00"/>
    </edge>
    <edge id=":93_1" function="internal">
        <lane id=":93_1_0" index="0" disallow="pedestrian" speed="5.50" length="4.13" width="3.20" shape="-206.37,-198.21 -206.16,-197.15 -205.71,-196.28 -205.00,-195.59 -204.05,-195.09"/>
    </edge>
    <edge id=":93_c0" function="crossing" crossingEdges="-94 94">
        <lane id=":93_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-205.35,-197.29 -207.61,-191.30" outlineShape="-203.45,-196.68 -205.78,-190.50 -209.95,-190.76 -208.37,-189.63 -206.45,-188.72 -205.74,-190.60 -209.48,-192.01 -207.22,-198.00 -204.77,-198.32 -204.71,-197.92 -204.59,-197.56 -204.41,-197.25 -204.16,-196.98 -203.85,-196.76"/>
    </edge>
    <edge id=":93_w0" function="walkingarea">
        <lane id=":93_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.78" width="4.00" shape="-211.16,-197.89 -213.15,-197.76 -212.84,-195.65 -212.21,-193.79 -211.25,-192.16 -209.97,-190.78 -208.37,-189.63 -206.45,-188.72 -205.74,-190.60 -207.30,-191.33 -208.59,-192.25 -209.62,-193.37 -210.39,-194.69 -210.91,-196.19"/>
    </edge>
    <edge id=":93_w1" function="walkingarea">
        <lane id=":93_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.75" width="4.00" shape="-203.48,-196.58 -202.78,-198.46 -204.77,-198.32 -204.71,-197.92 -204.59,-197.56 -204.41,-197.25 -204.16,-196.98 -203.85,-196.76"/>
    </edge>
    <edge id=":95_w0" function="walkingarea">
        <lane id=":95_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="10.88,-181.05 11.32,-179.10 9.04,-189.24 9.48,-187.29"/>
    </edge>

    <edge id="-114" from="113" to="87" priority="-1">
        <lane id="-114_0" index="0" allow="pedestrian" speed="13.89" length="71.53" width="2.00" shape="-86.64,-236.29 -102.60,-166.56"/>
        <lane id="-114_1" index="1" disallow="pedestrian" speed="13.89" length="71.53" width="3.20" shape="-89.18,-236.87 -105.14,-167.14"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" allow="pedestrian" speed="13.89" length="110.14" width="2.00" shape="43.82,-112.12 7.33,-8.20"/>
        <lane id="-17_1" index="1" disallow="pedestrian" speed="13.89" length="110.14" width="3.20" shape="41.37,-112.98 4.88,-9.06"/>
    </edge>
    <edge id="-204" from="203" to="87" priority="-1">
        <lane id="-204_0" index="0" allow="pedestrian" speed="13.89" length="98.03" width="2.00" shape="-182.07,-77.48 -118.81,-152.38"/>
        <lane id="-204_1" index="1" disallow="pedestrian" speed="13.89" length="98.03" width="3.20" shape="-180.08,-75.80 -116.83,-150.70"/>
    </edge>
    <edge id="-211" from="210" to="16" priority="-1">
        <lane id="-211_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="16.26,-197.56 43.83,-118.33"/>
        <lane id="-211_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.20" shape="13.80,-196.70 41.37,-117.47"/>
    </edge>
    <edge id="-215" from="210" to="113" priority="-1">
        <lane id="-215_0" index="0" allow="pedestrian" speed="13.89" length="96.73" width="2.00" shape="3.51,-198.57 -85.27,-236.98"/>
        <lane id="-215_1" index="1" disallow="pedestrian" speed="13.89" length="96.73" width="3.20" shape="4.54,-200.96 -84.24,-239.37"/>
    </edge>
    <edge id="-226" from="225" to="210" priority="-1">
        <lane id="-226_0" index="0" allow="pedestrian" speed="13.89" length="62.86" width="2.00" shape="48.24,-258.37 17.74,-203.41"/>
        <lane id="-226_1" index="1" disallow="pedestrian" speed="13.89" length="62.86" width="3.20" shape="45.97,-259.63 15.46,-204.67"/>
    </edge>
    <edge id="-238" from="237" to="225" priority="-1">
        <lane id="-238_0" index="0" allow="pedestrian" speed="13.89" length="111.39" width="2.00" shape="161.62,-243.29 51.48,-259.96"/>
        <lane id="-238_1" index="1" disallow="pedestrian" speed="13.89" length="111.39" width="3.20" shape="162.00,-245.86 51.87,-262.53"/>
    </edge>
    <edge id="-244" from="243" to="225" priority="-1">
        <lane id="-244_0" index="0" allow="pedestrian" speed="13.89" length="110.28" width="2.00" shape="11.13,-374.05 49.40,-270.62"/>
        <lane id="-244_1" index="1" disallow="pedestrian" speed="13.89" length="110.28" width="3.20" shape="8.69,-373.15 46.96,-269.72"/>
    </edge>
    <edge id="-254" from="253" to="237" priority="-1">
        <lane id="-254_0" index="0" allow="pedestrian" speed="13.89" length="95.53" width="2.00" shape="209.63,-150.84 169.72,-237.63"/>
        <lane id="-254_1" index="1" disallow="pedestrian" speed="13.89" length="95.53" width="3.20" shape="211.99,-151.92 172.08,-238.72"/>
    </edge>
    <edge id="-276" from="275" to="237" priority="-1">
        <lane id="-276_0" index="0" allow="pedestrian" speed="13.89" length="77.21" width="2.00" shape="252.54,-273.88 180.65,-245.71"/>
        <lane id="-276_1" index="1" disallow="pedestrian" speed="13.89" length="77.21" width="3.20" shape="251.59,-276.30 179.70,-248.14"/>
    </edge>
    <edge id="-286" from="285" to="237" priority="-1">
        <lane id="-286_0" index="0" allow="pedestrian" speed="13.89" length="91.34" width="2.00" shape="171.33,-347.00 174.29,-255.70"/>
        <lane id="-286_1" index="1" disallow="pedestrian" speed="13.89" length="91.34" width="3.20" shape="168.73,-346.91 171.70,-255.62"/>
    </edge>
    <edge id="-288" from="287" to="243" priority="-1">
        <lane id="-288_0" index="0" allow="pedestrian" speed="13.89" length="111.84" width="2.00" shape="125.16,-372.85 13.41,-377.19"/>
        <lane id="-288_1" index="1" disallow="pedestrian" speed="13.89" length="111.84" width="3.20" shape="125.26,-375.45 13.51,-379.79"/>
    </edge>
    <edge id="-294" from="293" to="243" priority="-1">
        <lane id="-294_0" index="0" allow="pedestrian" speed="13.89" length="88.57" width="2.00" shape="-44.40,-461.68 4.70,-387.97"/>
        <lane id="-294_1" index="1" disallow="pedestrian" speed="13.89" length="88.57" width="3.20" shape="-46.57,-460.24 2.54,-386.53"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" allow="pedestrian" speed="13.89" length="65.92" width="2.00" shape="6.42,74.42 -2.93,9.17"/>
        <lane id="-3_1" index="1" disallow="pedestrian" speed="13.89" length="65.92" width="3.20" shape="9.00,74.05 -0.36,8.80"/>
    </edge>
    <edge id="-404" from="403" to="253" priority="-1">
        <lane id="-404_0" index="0" allow="pedestrian" speed="13.89" length="67.00" width="2.00" shape="200.45,-70.02 211.41,-136.11"/>
        <lane id="-404_1" index="1" disallow="pedestrian" speed="13.89" length="67.00" width="3.20" shape="203.01,-69.59 213.98,-135.69"/>
    </edge>
    <edge id="-410" from="409" to="253" priority="-1">
        <lane id="-410_0" index="0" allow="pedestrian" speed="13.89" length="75.13" width="2.00" shape="295.98,-166.73 224.75,-142.81"/>
        <lane id="-410_1" index="1" disallow="pedestrian" speed="13.89" length="75.13" width="3.20" shape="295.15,-169.19 223.92,-145.28"/>
    </edge>
    <edge id="-440" from="439" to="253" priority="-1">
        <lane id="-440_0" index="0" allow="pedestrian" speed="13.89" length="78.54" width="2.00" shape="129.82,-133.27 207.12,-147.15"/>
        <lane id="-440_1" index="1" disallow="pedestrian" speed="13.89" length="78.54" width="3.20" shape="130.28,-130.71 207.58,-144.59"/>
    </edge>
    <edge id="-444" from="443" to="287" priority="-1">
        <lane id="-444_0" index="0" allow="pedestrian" speed="13.89" length="89.55" width="2.00" shape="182.81,-459.66 138.25,-381.98"/>
        <lane id="-444_1" index="1" disallow="pedestrian" speed="13.89" length="89.55" width="3.20" shape="180.56,-460.95 136.00,-383.27"/>
    </edge>
    <edge id="-464" from="463" to="287" priority="-1">
        <lane id="-464_0" index="0" allow="pedestrian" speed="13.89" length="106.59" width="2.00" shape="237.96,-336.02 137.01,-370.20"/>
        <lane id="-464_1" index="1" disallow="pedestrian" speed="13.89" length="106.59" width="3.20" shape="238.80,-338.48 137.84,-372.67"/>
    </edge>
    <edge id="-5" from="4" to="1" priority="-1">
        <lane id="-5_0" index="0" allow="pedestrian" speed="13.89" length="79.22" width="2.00" shape="-84.13,29.75 -10.78,-0.14"/>
        <lane id="-5_1" index="1" disallow="pedestrian" speed="13.89" length="79.22" width="3.20" shape="-83.15,32.16 -9.79,2.26"/>
    </edge>
    <edge id="-571" from="570" to="93" priority="-1">
        <lane id="-571_0" index="0" allow="pedestrian" speed="13.89" length="83.53" width="2.00" shape="-209.39,-281.73 -203.77,-198.39"/>
        <lane id="-571_1" index="1" disallow="pedestrian" speed="13.89" length="83.53" width="3.20" shape="-211.98,-281.56 -206.37,-198.21"/>
    </edge>
    <edge id="-71" from="70" to="1" priority="-1">
        <lane id="-71_0" index="0" allow="pedestrian" speed="13.89" length="84.44" width="2.00" shape="-64.69,-69.16 -4.33,-10.11"/>
        <lane id="-71_1" index="1" disallow="pedestrian" speed="13.89" length="84.44" width="3.20" shape="-66.51,-67.30 -6.15,-8.25"/>
    </edge>
    <edge id="-88" from="87" to="70" priority="-1">
        <lane id="-88_0" index="0" allow="pedestrian" speed="13.89" length="88.10" width="2.00" shape="-100.95,-149.86 -64.90,-69.47"/>
        <lane id="-88_1" index="1" disallow="pedestrian" speed="13.89" length="88.10" width="3.20" shape="-103.32,-148.80 -67.27,-68.40"/>
    </edge>
    <edge id="-94" from="93" to="87" priority="-1">
        <lane id="-94_0" index="0" allow="pedestrian" speed="13.89" length="92.85" width="2.00" shape="-203.13,-197.52 -116.25,-164.74"/>
        <lane id="-94_1" index="1" disallow="pedestrian" speed="13.89" length="92.85" width="3.20" shape="-204.05,-195.09 -117.17,-162.31"/>
    </edge>
    <edge id="-96" from="95" to="87" priority="-1">
        <lane id="-96_0" index="0" allow="pedestrian" speed="13.89" length="111.86" width="2.00" shape="11.10,-180.07 -98.07,-155.65"/>
        <lane id="-96_1" index="1" disallow="pedestrian" speed="13.89" length="111.86" width="3.20" shape="10.53,-182.61 -98.64,-158.18"/>
    </edge>
    <edge id="114" from="87" to="113" priority="-1">
        <lane id="114_0" index="0" allow="pedestrian" speed="13.89" length="71.53" width="2.00" shape="-110.79,-168.43 -94.83,-238.16"/>
        <lane id="114_1" index="1" disallow="pedestrian" speed="13.89" length="71.53" width="3.20" shape="-108.25,-167.85 -92.29,-237.58"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" allow="pedestrian" speed="13.89" length="110.14" width="2.00" shape="-0.59,-10.98 35.89,-114.91"/>
        <lane id="17_1" index="1" disallow="pedestrian" speed="13.89" length="110.14" width="3.20" shape="1.86,-10.12 38.35,-114.04"/>
    </edge>
    <edge id="204" from="87" to="203" priority="-1">
        <lane id="204_0" index="0" allow="pedestrian" speed="13.89" length="98.03" width="2.00" shape="-112.40,-146.96 -175.65,-72.06"/>
        <lane id="204_1" index="1" disallow="pedestrian" speed="13.89" length="98.03" width="3.20" shape="-114.38,-148.63 -177.64,-73.74"/>
    </edge>
    <edge id="211" from="16" to="210" priority="-1">
        <lane id="211_0" index="0" allow="pedestrian" speed="13.89" length="83.89" width="2.00" shape="35.90,-115.57 8.32,-194.80"/>
        <lane id="211_1" index="1" disallow="pedestrian" speed="13.89" length="83.89" width="3.20" shape="38.35,-116.42 10.78,-195.65"/>
    </edge>
    <edge id="215" from="113" to="210" priority="-1">
        <lane id="215_0" index="0" allow="pedestrian" speed="13.89" length="96.73" width="2.00" shape="-81.93,-244.69 6.84,-206.28"/>
        <lane id="215_1" index="1" disallow="pedestrian" speed="13.89" length="96.73" width="3.20" shape="-82.97,-242.31 5.81,-203.89"/>
    </edge>
    <edge id="226" from="210" to="225" priority="-1">
        <lane id="226_0" index="0" allow="pedestrian" speed="13.89" length="62.86" width="2.00" shape="10.39,-207.49 40.90,-262.45"/>
        <lane id="226_1" index="1" disallow="pedestrian" speed="13.89" length="62.86" width="3.20" shape="12.67,-206.23 43.17,-261.19"/>
    </edge>
    <edge id="238" from="225" to="237" priority="-1">
        <lane id="238_0" index="0" allow="pedestrian" speed="13.89" length="111.39" width="2.00" shape="52.73,-268.27 162.87,-251.60"/>
        <lane id="238_1" index="1" disallow="pedestrian" speed="13.89" length="111.39" width="3.20" shape="52.34,-265.70 162.48,-249.03"/>
    </edge>
    <edge id="244" from="225" to="243" priority="-1">
        <lane id="244_0" index="0" allow="pedestrian" speed="13.89" length="110.28" width="2.00" shape="41.53,-267.71 3.25,-371.13"/>
        <lane id="244_1" index="1" disallow="pedestrian" speed="13.89" length="110.28" width="3.20" shape="43.96,-268.61 5.69,-372.04"/>
    </edge>
    <edge id="254" from="237" to="253" priority="-1">
        <lane id="254_0" index="0" allow="pedestrian" speed="13.89" length="95.53" width="2.00" shape="177.35,-241.14 217.26,-154.35"/>
        <lane id="254_1" index="1" disallow="pedestrian" speed="13.89" length="95.53" width="3.20" shape="174.99,-240.06 214.90,-153.26"/>
    </edge>
    <edge id="276" from="237" to="275" priority="-1">
        <lane id="276_0" index="0" allow="pedestrian" speed="13.89" length="77.21" width="2.00" shape="177.59,-253.54 249.48,-281.70"/>
        <lane id="276_1" index="1" disallow="pedestrian" speed="13.89" length="77.21" width="3.20" shape="178.53,-251.11 250.43,-279.28"/>
    </edge>
    <edge id="286" from="237" to="285" priority="-1">
        <lane id="286_0" index="0" allow="pedestrian" speed="13.89" length="91.34" width="2.00" shape="165.90,-255.43 162.93,-346.72"/>
        <lane id="286_1" index="1" disallow="pedestrian" speed="13.89" length="91.34" width="3.20" shape="168.50,-255.52 165.53,-346.81"/>
    </edge>
    <edge id="288" from="243" to="287" priority="-1">
        <lane id="288_0" index="0" allow="pedestrian" speed="13.89" length="111.84" width="2.00" shape="13.73,-385.59 125.49,-381.25"/>
        <lane id="288_1" index="1" disallow="pedestrian" speed="13.89" length="111.84" width="3.20" shape="13.63,-382.99 125.39,-378.65"/>
    </edge>
    <edge id="294" from="243" to="293" priority="-1">
        <lane id="294_0" index="0" allow="pedestrian" speed="13.89" length="88.57" width="2.00" shape="-2.29,-383.32 -51.40,-457.02"/>
        <lane id="294_1" index="1" disallow="pedestrian" speed="13.89" length="88.57" width="3.20" shape="-0.12,-384.76 -49.23,-458.46"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" allow="pedestrian" speed="13.89" length="65.92" width="2.00" shape="5.39,7.97 14.74,73.22"/>
        <lane id="3_1" index="1" disallow="pedestrian" speed="13.89" length="65.92" width="3.20" shape="2.81,8.34 12.16,73.59"/>
    </edge>
    <edge id="404" from="253" to="403" priority="-1">
        <lane id="404_0" index="0" allow="pedestrian" speed="13.89" length="67.00" width="2.00" shape="219.70,-134.74 208.73,-68.64"/>
        <lane id="404_1" index="1" disallow="pedestrian" speed="13.89" length="67.00" width="3.20" shape="217.13,-135.16 206.17,-69.07"/>
    </edge>
    <edge id="410" from="253" to="409" priority="-1">
        <lane id="410_0" index="0" allow="pedestrian" speed="13.89" length="75.13" width="2.00" shape="222.08,-150.78 293.30,-174.69"/>
        <lane id="410_1" index="1" disallow="pedestrian" speed="13.89" length="75.13" width="3.20" shape="222.90,-148.31 294.13,-172.23"/>
    </edge>
    <edge id="440" from="253" to="439" priority="-1">
        <lane id="440_0" index="0" allow="pedestrian" speed="13.89" length="78.54" width="2.00" shape="208.61,-138.88 131.30,-125.01"/>
        <lane id="440_1" index="1" disallow="pedestrian" speed="13.89" length="78.54" width="3.20" shape="208.15,-141.44 130.84,-127.57"/>
    </edge>
    <edge id="444" from="287" to="443" priority="-1">
        <lane id="444_0" index="0" allow="pedestrian" speed="13.89" length="89.55" width="2.00" shape="130.97,-386.16 175.53,-463.84"/>
        <lane id="444_1" index="1" disallow="pedestrian" speed="13.89" length="89.55" width="3.20" shape="133.22,-384.87 177.78,-462.55"/>
    </edge>
    <edge id="464" from="287" to="463" priority="-1">
        <lane id="464_0" index="0" allow="pedestrian" speed="13.89" length="106.59" width="2.00" shape="139.70,-378.16 240.66,-343.98"/>
        <lane id="464_1" index="1" disallow="pedestrian" speed="13.89" length="106.59" width="3.20" shape="138.87,-375.70 239.82,-341.52"/>
    </edge>
    <edge id="5" from="1" to="4" priority="-1">
        <lane id="5_0" index="0" allow="pedestrian" speed="13.89" length="79.22" width="2.00" shape="-7.61,7.63 -80.97,37.53"/>
        <lane id="5_1" index="1" disallow="pedestrian" speed="13.89" length="79.22" width="3.20" shape="-8.59,5.23 -81.95,35.12"/>
    </edge>
    <edge id="571" from="93" to="570" priority="-1">
        <lane id="571_0" index="0" allow="pedestrian" speed="13.89" length="83.53" width="2.00" shape="-212.16,-197.82 -217.77,-281.17"/>
        <lane id="571_1" index="1" disallow="pedestrian" speed="13.89" length="83.53" width="3.20" shape="-209.56,-198.00 -215.18,-281.34"/>
    </edge>
    <edge id="71" from="1" to="70" priority="-1">
        <lane id="71_0" index="0" allow="pedestrian" speed="13.89" length="84.44" width="2.00" shape="-10.20,-4.11 -70.56,-63.16"/>
        <lane id="71_1" index="1" disallow="pedestrian" speed="13.89" length="84.44" width="3.20" shape="-8.39,-5.97 -68.74,-65.02"/>
    </edge>
    <edge id="88" from="70" to="87" priority="-1">
        <lane id="88_0" index="0" allow="pedestrian" speed="13.89" length="88.10" width="2.00" shape="-72.57,-66.03 -108.61,-146.42"/>
        <lane id="88_1" index="1" disallow="pedestrian" speed="13.89" length="88.10" width="3.20" shape="-70.19,-67.10 -106.24,-147.49"/>
    </edge>
    <edge id="94" from="87" to="93" priority="-1">
        <lane id="94_0" index="0" allow="pedestrian" speed="13.89" length="92.85" width="2.00" shape="-119.22,-156.88 -206.09,-189.66"/>
        <lane id="94_1" index="1" disallow="pedestrian" speed="13.89" length="92.85" width="3.20" shape="-118.30,-159.32 -205.18,-192.09"/>
    </edge>
    <edge id="96" from="87" to="95" priority="-1">
        <lane id="96_0" index="0" allow="pedestrian" speed="13.89" length="111.86" width="2.00" shape="-99.90,-163.84 9.26,-188.27"/>
        <lane id="96_1" index="1" disallow="pedestrian" speed="13.89" length="111.86" width="3.20" shape="-99.33,-161.31 9.83,-185.73"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="26" state="gGGrrrrrrrrrrrrG"/>
        <phase duration="5"  state="gGGrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrrrrrrr"/>
        <phase duration="26" state="rrrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="rrrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrrrrryyyrrrrrrr"/>
        <phase duration="26" state="rrrGGgrrrrrrrrGr"/>
        <phase duration="5"  state="rrrGGgrrrrrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrrrrrr"/>
        <phase duration="26" state="rrrrrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="237" type="static" programID="0" offset="0">
        <phase duration="17" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="17" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="253" type="static" programID="0" offset="0">
        <phase duration="17" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="17" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="87" type="static" programID="0" offset="0">
        <phase duration="26" state="rrrrrrrrGGGgrrrrgGggrrrGr"/>
        <phase duration="5"  state="rrrrrrrrGGGgrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrryyyyrrrrr"/>
        <phase duration="26" state="rrrrGGGgrrrrgGggrrrrrrGrr"/>
        <phase duration="5"  state="rrrrGGGgrrrrgGggrrrrrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrrrrrrr"/>
        <phase duration="26" state="gGGgrrrrrrrrrrrrrrrrrGrrG"/>
        <phase duration="5"  state="gGGgrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrGGGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="0.00" y="0.00" incLanes="-3_0 -3_1 -17_0 -17_1 -71_0 -71_1 -5_0 -5_1 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_12_0 :1_13_0 :1_2_0 :1_3_0 :1_14_0 :1_15_0 :1_16_0 :1_7_0 :1_17_0 :1_18_0 :1_19_0 :1_20_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="-3.92,9.31 6.38,7.83 5.94,4.47 5.79,1.94 5.92,-0.16 6.37,-2.22 7.15,-4.66 8.27,-7.87 -1.54,-11.31 -2.07,-10.42 -2.39,-10.25 -2.76,-10.26 -3.18,-10.45 -3.63,-10.83 -10.90,-3.39 -10.22,-2.44 -10.16,-2.03 -10.30,-1.66 -10.63,-1.34 -11.15,-1.07 -7.23,8.56 -5.52,8.10 -4.89,8.13 -4.41,8.34 -4.09,8.74">
        <request index="0"  response="1001000100010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111100110000" foes="0101111100110000" cont="1"/>
        <request index="2"  response="0011110001110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0011100000000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="1010100100000111" foes="1010100110000111" cont="1"/>
        <request index="5"  response="0110011100000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000100" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000100010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111100110" foes="1010000111100110" cont="1"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="113" type="priority" x="-89.34" y="-243.32" incLanes="-215_0 -215_1 114_0 114_1 :113_w1_0" intLanes=":113_0_0 :113_1_0 :113_c0_0" shape="-85.67,-236.06 -81.54,-245.61 -85.12,-246.79 -88.22,-247.01 -90.84,-246.29 -92.98,-244.61 -94.63,-241.97 -95.80,-238.38">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="40.46" y="-115.23" incLanes="-211_0 -211_1 17_0 17_1 :16_w1_0" intLanes=":16_0_0 :16_1_0 :16_c0_0" shape="44.77,-118.66 34.95,-115.24 44.76,-111.79 45.52,-114.29 45.62,-115.22 45.53,-116.16 45.24,-117.25">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="2" type="dead_end" x="10.58" y="73.82" incLanes="3_0 3_1" intLanes="" shape="10.58,73.82 15.73,73.08 10.58,73.82"/>
    <junction id="203" type="dead_end" x="-178.86" y="-74.77" incLanes="204_0 204_1" intLanes="" shape="-178.86,-74.77 -174.89,-71.41 -178.86,-74.77"/>
    <junction id="210" type="priority" x="10.99" y="-199.91" incLanes="211_0 211_1 -226_0 -226_1 215_0 215_1 :210_w1_0 :210_w2_0 :210_w0_0" intLanes=":210_6_0 :210_7_0 :210_2_0 :210_3_0 :210_8_0 :210_5_0 :210_c0_0 :210_c1_0 :210_c2_0" shape="7.38,-194.47 17.20,-197.89 17.12,-199.13 17.29,-199.91 17.59,-200.81 18.03,-201.81 18.61,-202.93 9.52,-207.97 8.91,-207.26 8.55,-207.07 8.16,-207.00 7.72,-207.04 7.24,-207.20 3.11,-197.65 5.24,-196.58 6.04,-196.05 6.66,-195.52 7.11,-194.99">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="225" type="priority" x="47.05" y="-264.88" incLanes="-238_0 -238_1 -244_0 -244_1 226_0 226_1 :225_w1_0 :225_w2_0 :225_w0_0" intLanes=":225_0_0 :225_1_0 :225_6_0 :225_3_0 :225_7_0 :225_8_0 :225_c0_0 :225_c1_0 :225_c2_0" shape="51.33,-258.97 52.88,-269.26 51.70,-269.58 51.24,-269.84 50.86,-270.15 50.56,-270.53 50.34,-270.97 40.59,-267.36 40.86,-265.96 40.82,-265.23 40.67,-264.48 40.41,-263.72 40.02,-262.93 49.12,-257.89 49.68,-258.59 50.03,-258.81 50.42,-258.95 50.85,-259.01">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="237" type="traffic_light" x="170.40" y="-246.21" incLanes="-254_0 -254_1 -276_0 -276_1 -286_0 -286_1 238_0 238_1 :237_w1_0 :237_w2_0 :237_w3_0 :237_w0_0" intLanes=":237_12_0 :237_1_0 :237_13_0 :237_14_0 :237_4_0 :237_15_0 :237_16_0 :237_7_0 :237_17_0 :237_18_0 :237_10_0 :237_19_0 :237_c0_0 :237_c1_0 :237_c2_0 :237_c3_0" shape="168.81,-237.22 178.26,-241.56 178.20,-242.73 178.53,-243.27 179.11,-243.80 179.94,-244.30 181.01,-244.78 177.22,-254.47 176.18,-254.28 175.81,-254.42 175.54,-254.71 175.36,-255.15 175.29,-255.74 164.90,-255.40 164.74,-253.70 164.48,-253.14 164.11,-252.77 163.62,-252.58 163.02,-252.59 161.47,-242.30 164.67,-241.38 165.99,-240.62 167.12,-239.68 168.06,-238.54">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="243" type="priority" x="3.79" y="-381.77" incLanes="244_0 244_1 -288_0 -288_1 -294_0 -294_1 :243_w1_0 :243_w2_0 :243_w0_0" intLanes=":243_0_0 :243_6_0 :243_2_0 :243_3_0 :243_7_0 :243_5_0 :243_c0_0 :243_c1_0 :243_c2_0" shape="2.31,-370.79 12.06,-374.40 11.90,-375.43 12.04,-375.78 12.33,-376.03 12.78,-376.17 13.37,-376.19 13.77,-386.59 11.56,-386.72 9.69,-386.92 8.15,-387.21 6.94,-387.57 6.07,-388.01 5.54,-388.53 -3.12,-382.76 -1.61,-380.40 -0.60,-378.59 0.11,-377.03 0.70,-375.42 1.37,-373.43">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="253" type="traffic_light" x="217.09" y="-144.67" incLanes="-410_0 -410_1 254_0 254_1 -440_0 -440_1 -404_0 -404_1 :253_w1_0 :253_w2_0 :253_w3_0 :253_w0_0" intLanes=":253_12_0 :253_1_0 :253_13_0 :253_14_0 :253_4_0 :253_15_0 :253_16_0 :253_7_0 :253_17_0 :253_18_0 :253_10_0 :253_19_0 :253_c0_0 :253_c1_0 :253_c2_0 :253_c3_0" shape="225.07,-141.86 221.76,-151.72 220.52,-151.78 219.91,-152.16 219.32,-152.79 218.74,-153.66 218.17,-154.76 208.72,-150.42 208.90,-149.36 208.70,-148.94 208.31,-148.60 207.72,-148.33 206.95,-148.13 208.79,-137.90 209.84,-137.87 210.18,-137.67 210.39,-137.33 210.47,-136.87 210.43,-136.28 220.69,-134.57 221.63,-138.12 222.29,-139.48 223.09,-140.55 224.01,-141.35">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="275" type="dead_end" x="251.01" y="-277.79" incLanes="276_0 276_1" intLanes="" shape="251.01,-277.79 249.11,-282.63 251.01,-277.79"/>
    <junction id="285" type="dead_end" x="167.13" y="-346.86" incLanes="286_0 286_1" intLanes="" shape="167.13,-346.86 161.93,-346.69 167.13,-346.86"/>
    <junction id="287" type="priority" x="130.47" y="-376.85" incLanes="-464_0 -464_1 -444_0 -444_1 288_0 288_1 :287_w1_0 :287_w2_0 :287_w0_0" intLanes=":287_0_0 :287_6_0 :287_2_0 :287_3_0 :287_7_0 :287_5_0 :287_c0_0 :287_c1_0 :287_c2_0" shape="136.69,-369.26 140.02,-379.11 139.08,-379.66 138.85,-380.02 138.78,-380.45 138.87,-380.93 139.12,-381.48 130.10,-386.66 128.45,-384.17 127.67,-383.31 126.92,-382.70 126.21,-382.35 125.53,-382.25 125.12,-371.85 127.65,-371.71 129.51,-371.50 131.02,-371.18 132.51,-370.72 134.29,-370.09">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="293" type="dead_end" x="-47.90" y="-459.35" incLanes="294_0 294_1" intLanes="" shape="-47.90,-459.35 -52.23,-456.47 -47.90,-459.35"/>
    <junction id="4" type="dead_end" x="-82.55" y="33.64" incLanes="5_0 5_1" intLanes="" shape="-82.55,33.64 -80.59,38.46 -82.55,33.64"/>
    <junction id="403" type="dead_end" x="204.59" y="-69.33" incLanes="404_0 404_1" intLanes="" shape="204.59,-69.33 209.72,-68.48 204.59,-69.33"/>
    <junction id="409" type="dead_end" x="294.64" y="-170.71" incLanes="410_0 410_1" intLanes="" shape="294.64,-170.71 292.98,-175.64 294.64,-170.71"/>
    <junction id="439" type="dead_end" x="130.56" y="-129.14" incLanes="440_0 440_1" intLanes="" shape="130.56,-129.14 131.48,-124.02 130.56,-129.14"/>
    <junction id="443" type="dead_end" x="179.17" y="-461.75" incLanes="444_0 444_1" intLanes="" shape="179.17,-461.75 174.66,-464.34 179.17,-461.75"/>
    <junction id="463" type="dead_end" x="239.31" y="-340.00" incLanes="464_0 464_1" intLanes="" shape="239.31,-340.00 240.98,-344.93 239.31,-340.00"/>
    <junction id="570" type="dead_end" x="-213.58" y="-281.45" incLanes="571_0 571_1" intLanes="" shape="-213.58,-281.45 -218.77,-281.10 -213.58,-281.45"/>
    <junction id="70" type="priority" x="-68.33" y="-66.85" incLanes="71_0 71_1 -88_0 -88_1 :70_w1_0" intLanes=":70_0_0 :70_1_0 :70_c0_0" shape="-71.26,-62.44 -63.99,-69.88 -73.48,-65.62 -72.86,-64.31 -72.59,-63.88 -72.28,-63.48 -71.85,-63.03">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="87" type="traffic_light" x="-108.98" y="-157.51" incLanes="88_0 88_1 -96_0 -96_1 -114_0 -114_1 -94_0 -94_1 -204_0 -204_1 :87_w1_0 :87_w2_0 :87_w3_0 :87_w4_0 :87_w0_0" intLanes=":87_20_0 :87_21_0 :87_2_0 :87_22_0 :87_23_0 :87_24_0 :87_6_0 :87_25_0 :87_26_0 :87_27_0 :87_10_0 :87_28_0 :87_29_0 :87_13_0 :87_30_0 :87_31_0 :87_32_0 :87_17_0 :87_33_0 :87_34_0 :87_c0_0 :87_c1_0 :87_c2_0 :87_c3_0 :87_c4_0" shape="-109.52,-146.01 -100.03,-150.27 -100.50,-152.34 -100.29,-153.15 -99.77,-153.81 -98.96,-154.31 -97.85,-154.67 -100.12,-164.82 -101.16,-164.79 -101.47,-164.98 -101.66,-165.30 -101.71,-165.75 -101.63,-166.33 -111.76,-168.65 -112.65,-166.47 -113.28,-165.82 -114.03,-165.48 -114.90,-165.43 -115.90,-165.68 -119.57,-155.95 -118.74,-155.31 -118.64,-154.86 -118.74,-154.33 -119.06,-153.72 -119.58,-153.02 -111.63,-146.31 -110.82,-146.96 -110.46,-147.00 -110.12,-146.86 -109.81,-146.53">
        <request index="0"  response="1000100001000010000100000" foes="1000100001000010000100000" cont="1"/>
        <request index="1"  response="0100111111000110001100000" foes="0100111111000110001100000" cont="1"/>
        <request index="2"  response="0010111100111110010100000" foes="0010111100111110011100000" cont="0"/>
        <request index="3"  response="0001111000110001111100000" foes="0001111000110001111100000" cont="1"/>
        <request index="4"  response="0001110000000001000000000" foes="0001110000100001000000000" cont="1"/>
        <request index="5"  response="1001010000000011000001111" foes="1001010001100011000001111" cont="1"/>
        <request index="6"  response="0101001110000111000001110" foes="0101001111100111000001110" cont="0"/>
        <request index="7"  response="0011001100011111000001100" foes="0011001100011111000001100" cont="1"/>
        <request index="8"  response="0011000000000000000001000" foes="0011001000010000000001000" cont="1"/>
        <request index="9"  response="0010100000100000010111000" foes="0010111000110000011111000" cont="1"/>
        <request index="10" response="1010000001100000010100011" foes="1010011001110000011100111" cont="0"/>
        <request index="11" response="0110000111100000010000010" foes="0110000111110000011000110" cont="1"/>
        <request index="12" response="0110000100000000000000100" foes="0110000100000000010000100" cont="1"/>
        <request index="13" response="0101001100000111100001000" foes="0101001100000111110001100" cont="0"/>
        <request index="14" response="0100111100000111001111100" foes="0100111100000111001111100" cont="1"/>
        <request index="15" response="1100011100000110001100011" foes="1100011100000110001100011" cont="1"/>
        <request index="16" response="1100000000000000000000010" foes="1100000000000100001000010" cont="1"/>
        <request index="17" response="1010000001101000010000010" foes="1010000001111100011000110" cont="0"/>
        <request index="18" response="1001000001100011110001010" foes="1001000001110011111001110" cont="1"/>
        <request index="19" response="1000100001100011000111010" foes="1000100001100011000111110" cont="1"/>
        <request index="20" response="0000000000000000000000000" foes="0000010000100001000011111" cont="0"/>
        <request index="21" response="0000000000000000000000000" foes="0000001000010000111111000" cont="0"/>
        <request index="22" response="0000000000000000000000000" foes="0000000100001111110000100" cont="0"/>
        <request index="23" response="0000000000000000000000000" foes="0000000011111100001000010" cont="0"/>
        <request index="24" response="0000000000000000000000000" foes="0000011111000010000100001" cont="0"/>
    </junction>
    <junction id="93" type="priority" x="-207.74" y="-194.77" incLanes="94_0 94_1 -571_0 -571_1 :93_w1_0" intLanes=":93_0_0 :93_1_0 :93_c0_0" shape="-206.45,-188.72 -202.78,-198.46 -213.15,-197.76 -212.84,-195.65 -212.21,-193.79 -211.25,-192.16 -209.97,-190.78 -208.37,-189.63">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="95" type="dead_end" x="10.18" y="-184.17" incLanes="96_0 96_1" intLanes="" shape="10.18,-184.17 9.04,-189.24 10.18,-184.17"/>

    <junction id=":1_12_0" type="internal" x="-4.59" y="4.43" incLanes=":1_0_0" intLanes=":1_4_0 :1_8_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_13_0" type="internal" x="-5.56" y="-3.14" incLanes=":1_1_0" intLanes=":1_4_0 :1_5_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0 :1_c0_0 :1_c2_0"/>
    <junction id=":1_14_0" type="internal" x="-5.03" y="3.35" incLanes=":1_4_0" intLanes=":1_0_0 :1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_11_0 :1_c1_0 :1_c3_0"/>
    <junction id=":1_15_0" type="internal" x="-5.14" y="-3.56" incLanes=":1_5_0" intLanes=":1_1_0 :1_2_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_16_0" type="internal" x="-0.46" y="-6.70" incLanes=":1_6_0" intLanes=":1_2_0 :1_10_0 :1_c1_0 :1_c2_0"/>
    <junction id=":1_17_0" type="internal" x="-5.10" y="3.19" incLanes=":1_8_0" intLanes=":1_0_0 :1_1_0 :1_4_0 :1_5_0 :1_10_0 :1_11_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_18_0" type="internal" x="-6.22" y="-2.46" incLanes=":1_9_0" intLanes=":1_1_0 :1_5_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_19_0" type="internal" x="0.17" y="-6.47" incLanes=":1_10_0" intLanes=":1_1_0 :1_2_0 :1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_c1_0 :1_c3_0"/>
    <junction id=":1_20_0" type="internal" x="1.61" y="4.47" incLanes=":1_11_0" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_7_0 :1_8_0 :1_c0_0 :1_c3_0"/>
    <junction id=":210_6_0" type="internal" x="8.04" y="-198.97" incLanes=":210_0_0" intLanes=":210_3_0 :210_c0_0 :210_c2_0"/>
    <junction id=":210_7_0" type="internal" x="10.32" y="-197.97" incLanes=":210_1_0 215_1" intLanes=":210_3_0 :210_4_0 :210_5_0 :210_c0_0 :210_c1_0"/>
    <junction id=":210_8_0" type="internal" x="9.39" y="-203.47" incLanes=":210_4_0" intLanes=":210_1_0 :210_c1_0 :210_c2_0"/>
    <junction id=":225_6_0" type="internal" x="48.56" y="-267.40" incLanes=":225_2_0" intLanes=":225_5_0 :225_c0_0 :225_c1_0"/>
    <junction id=":225_7_0" type="internal" x="44.32" y="-264.48" incLanes=":225_4_0" intLanes=":225_1_0 :225_c1_0 :225_c2_0"/>
    <junction id=":225_8_0" type="internal" x="44.88" y="-263.51" incLanes=":225_5_0 -244_1" intLanes=":225_1_0 :225_2_0 :225_3_0 :225_c0_0 :225_c2_0"/>
    <junction id=":237_12_0" type="internal" x="165.88" y="-244.73" incLanes=":237_0_0" intLanes=":237_4_0 :237_8_0 :237_c0_0 :237_c3_0"/>
    <junction id=":237_13_0" type="internal" x="171.04" y="-242.63" incLanes=":237_2_0 -286_1" intLanes=":237_4_0 :237_5_0 :237_6_0 :237_7_0 :237_10_0 :237_11_0 :237_c0_0 :237_c1_0"/>
    <junction id=":237_14_0" type="internal" x="174.87" y="-244.40" incLanes=":237_3_0" intLanes=":237_7_0 :237_11_0 :237_c0_0 :237_c1_0"/>
    <junction id=":237_15_0" type="internal" x="174.94" y="-247.01" incLanes=":237_5_0 238_1" intLanes=":237_1_0 :237_2_0 :237_7_0 :237_8_0 :237_9_0 :237_10_0 :237_c1_0 :237_c2_0"/>
    <junction id=":237_16_0" type="internal" x="174.39" y="-250.73" incLanes=":237_6_0" intLanes=":237_2_0 :237_10_0 :237_c1_0 :237_c2_0"/>
    <junction id=":237_17_0" type="internal" x="171.23" y="-250.78" incLanes=":237_8_0 -254_1" intLanes=":237_0_0 :237_1_0 :237_4_0 :237_5_0 :237_10_0 :237_11_0 :237_c2_0 :237_c3_0"/>
    <junction id=":237_18_0" type="internal" x="167.79" y="-251.49" incLanes=":237_9_0" intLanes=":237_1_0 :237_5_0 :237_c2_0 :237_c3_0"/>
    <junction id=":237_19_0" type="internal" x="166.98" y="-247.78" incLanes=":237_11_0 -276_1" intLanes=":237_1_0 :237_2_0 :237_3_0 :237_4_0 :237_7_0 :237_8_0 :237_c0_0 :237_c3_0"/>
    <junction id=":243_6_0" type="internal" x="4.60" y="-377.01" incLanes=":243_1_0 -294_1" intLanes=":243_3_0 :243_4_0 :243_5_0 :243_c0_0 :243_c1_0"/>
    <junction id=":243_7_0" type="internal" x="9.58" y="-383.34" incLanes=":243_4_0" intLanes=":243_1_0 :243_c1_0 :243_c2_0"/>
    <junction id=":253_12_0" type="internal" x="218.15" y="-139.05" incLanes=":253_0_0" intLanes=":253_4_0 :253_8_0 :253_c0_0 :253_c3_0"/>
    <junction id=":253_13_0" type="internal" x="220.30" y="-144.72" incLanes=":253_2_0 -440_1" intLanes=":253_4_0 :253_5_0 :253_6_0 :253_7_0 :253_10_0 :253_11_0 :253_c0_0 :253_c1_0"/>
    <junction id=":253_14_0" type="internal" x="218.57" y="-148.67" incLanes=":253_3_0" intLanes=":253_7_0 :253_11_0 :253_c0_0 :253_c1_0"/>
    <junction id=":253_15_0" type="internal" x="216.17" y="-148.85" incLanes=":253_5_0 -404_1" intLanes=":253_1_0 :253_2_0 :253_7_0 :253_8_0 :253_9_0 :253_10_0 :253_c1_0 :253_c2_0"/>
    <junction id=":253_16_0" type="internal" x="212.43" y="-147.72" incLanes=":253_6_0" intLanes=":253_2_0 :253_10_0 :253_c1_0 :253_c2_0"/>
    <junction id=":253_17_0" type="internal" x="212.37" y="-144.77" incLanes=":253_8_0 -410_1" intLanes=":253_0_0 :253_1_0 :253_4_0 :253_5_0 :253_10_0 :253_11_0 :253_c2_0 :253_c3_0"/>
    <junction id=":253_18_0" type="internal" x="212.29" y="-141.01" incLanes=":253_9_0" intLanes=":253_1_0 :253_5_0 :253_c2_0 :253_c3_0"/>
    <junction id=":253_19_0" type="internal" x="215.43" y="-140.81" incLanes=":253_11_0 254_1" intLanes=":253_1_0 :253_2_0 :253_3_0 :253_4_0 :253_7_0 :253_8_0 :253_c0_0 :253_c3_0"/>
    <junction id=":287_6_0" type="internal" x="133.90" y="-374.66" incLanes=":287_1_0 288_1" intLanes=":287_3_0 :287_4_0 :287_5_0 :287_c0_0 :287_c1_0"/>
    <junction id=":287_7_0" type="internal" x="130.88" y="-381.60" incLanes=":287_4_0" intLanes=":287_1_0 :287_c1_0 :287_c2_0"/>
    <junction id=":87_20_0" type="internal" x="-111.01" y="-151.02" incLanes=":87_0_0" intLanes=":87_5_0 :87_10_0 :87_15_0 :87_c0_0 :87_c4_0"/>
    <junction id=":87_21_0" type="internal" x="-114.70" y="-157.53" incLanes=":87_1_0" intLanes=":87_5_0 :87_6_0 :87_10_0 :87_11_0 :87_15_0 :87_16_0 :87_17_0 :87_18_0 :87_19_0 :87_c0_0 :87_c3_0"/>
    <junction id=":87_22_0" type="internal" x="-103.11" y="-159.87" incLanes=":87_3_0" intLanes=":87_5_0 :87_6_0 :87_7_0 :87_8_0 :87_9_0 :87_13_0 :87_14_0 :87_18_0 :87_19_0 :87_c0_0 :87_c1_0"/>
    <junction id=":87_23_0" type="internal" x="-104.21" y="-152.78" incLanes=":87_4_0" intLanes=":87_9_0 :87_14_0 :87_19_0 :87_c0_0 :87_c1_0"/>
    <junction id=":87_24_0" type="internal" x="-111.73" y="-151.63" incLanes=":87_5_0" intLanes=":87_0_0 :87_1_0 :87_2_0 :87_3_0 :87_9_0 :87_10_0 :87_14_0 :87_15_0 :87_19_0 :87_c1_0 :87_c4_0"/>
    <junction id=":87_25_0" type="internal" x="-103.91" y="-157.74" incLanes=":87_7_0 -94_1" intLanes=":87_2_0 :87_3_0 :87_9_0 :87_10_0 :87_11_0 :87_12_0 :87_13_0 :87_17_0 :87_18_0 :87_c1_0 :87_c2_0"/>
    <junction id=":87_26_0" type="internal" x="-103.47" y="-161.45" incLanes=":87_8_0" intLanes=":87_3_0 :87_13_0 :87_18_0 :87_c1_0 :87_c2_0"/>
    <junction id=":87_27_0" type="internal" x="-104.87" y="-152.48" incLanes=":87_9_0" intLanes=":87_3_0 :87_4_0 :87_5_0 :87_6_0 :87_7_0 :87_13_0 :87_14_0 :87_18_0 :87_19_0 :87_c0_0 :87_c2_0"/>
    <junction id=":87_28_0" type="internal" x="-107.83" y="-162.85" incLanes=":87_11_0 -204_1" intLanes=":87_1_0 :87_2_0 :87_6_0 :87_7_0 :87_13_0 :87_14_0 :87_15_0 :87_16_0 :87_17_0 :87_c2_0 :87_c3_0"/>
    <junction id=":87_29_0" type="internal" x="-109.82" y="-164.10" incLanes=":87_12_0" intLanes=":87_2_0 :87_7_0 :87_17_0 :87_c2_0 :87_c3_0"/>
    <junction id=":87_30_0" type="internal" x="-112.62" y="-160.00" incLanes=":87_14_0 -96_1" intLanes=":87_2_0 :87_3_0 :87_4_0 :87_5_0 :87_6_0 :87_9_0 :87_10_0 :87_11_0 :87_17_0 :87_18_0 :87_19_0 :87_c0_0 :87_c3_0"/>
    <junction id=":87_31_0" type="internal" x="-113.68" y="-160.34" incLanes=":87_15_0 -96_1" intLanes=":87_0_0 :87_1_0 :87_5_0 :87_6_0 :87_10_0 :87_11_0 :87_17_0 :87_18_0 :87_19_0 :87_c3_0 :87_c4_0"/>
    <junction id=":87_32_0" type="internal" x="-115.04" y="-156.64" incLanes=":87_16_0" intLanes=":87_1_0 :87_6_0 :87_11_0 :87_c3_0 :87_c4_0"/>
    <junction id=":87_33_0" type="internal" x="-111.81" y="-156.03" incLanes=":87_18_0 -114_1" intLanes=":87_1_0 :87_2_0 :87_3_0 :87_6_0 :87_7_0 :87_8_0 :87_9_0 :87_10_0 :87_13_0 :87_14_0 :87_15_0 :87_c1_0 :87_c4_0"/>
    <junction id=":87_34_0" type="internal" x="-113.42" y="-153.77" incLanes=":87_19_0 -114_1" intLanes=":87_1_0 :87_2_0 :87_3_0 :87_4_0 :87_5_0 :87_9_0 :87_10_0 :87_14_0 :87_15_0 :87_c0_0 :87_c4_0"/>

    <connection from="-114" to="96" fromLane="1" toLane="1" via=":87_8_0" tl="87" linkIndex="8" dir="r" state="o"/>
    <connection from="-114" to="-88" fromLane="1" toLane="1" via=":87_9_0" tl="87" linkIndex="9" dir="R" state="o"/>
    <connection from="-114" to="204" fromLane="1" toLane="1" via=":87_10_0" tl="87" linkIndex="10" dir="s" state="o"/>
    <connection from="-114" to="94" fromLane="1" toLane="1" via=":87_11_0" tl="87" linkIndex="11" dir="l" state="o"/>
    <connection from="-17" to="3" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="s" state="o"/>
    <connection from="-17" to="5" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="L" state="o"/>
    <connection from="-17" to="71" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="l" state="o"/>
    <connection from="-204" to="94" fromLane="1" toLane="1" via=":87_16_0" tl="87" linkIndex="16" dir="r" state="o"/>
    <connection from="-204" to="114" fromLane="1" toLane="1" via=":87_17_0" tl="87" linkIndex="17" dir="s" state="o"/>
    <connection from="-204" to="96" fromLane="1" toLane="1" via=":87_18_0" tl="87" linkIndex="18" dir="L" state="o"/>
    <connection from="-204" to="-88" fromLane="1" toLane="1" via=":87_19_0" tl="87" linkIndex="19" dir="l" state="o"/>
    <connection from="-211" to="-17" fromLane="1" toLane="1" via=":16_0_0" dir="s" state="M"/>
    <connection from="-215" to="-114" fromLane="1" toLane="1" via=":113_0_0" dir="r" state="M"/>
    <connection from="-226" to="-211" fromLane="1" toLane="1" via=":210_2_0" dir="r" state="m"/>
    <connection from="-226" to="-215" fromLane="1" toLane="1" via=":210_3_0" dir="l" state="m"/>
    <connection from="-238" to="-226" fromLane="1" toLane="1" via=":225_0_0" dir="r" state="m"/>
    <connection from="-238" to="244" fromLane="1" toLane="1" via=":225_1_0" dir="l" state="m"/>
    <connection from="-244" to="238" fromLane="1" toLane="1" via=":225_2_0" dir="r" state="m"/>
    <connection from="-244" to="-226" fromLane="1" toLane="1" via=":225_3_0" dir="l" state="m"/>
    <connection from="-254" to="-238" fromLane="1" toLane="1" via=":237_0_0" tl="237" linkIndex="0" dir="r" state="o"/>
    <connection from="-254" to="286" fromLane="1" toLane="1" via=":237_1_0" tl="237" linkIndex="1" dir="s" state="o"/>
    <connection from="-254" to="276" fromLane="1" toLane="1" via=":237_2_0" tl="237" linkIndex="2" dir="l" state="o"/>
    <connection from="-276" to="254" fromLane="1" toLane="1" via=":237_3_0" tl="237" linkIndex="3" dir="r" state="o"/>
    <connection from="-276" to="-238" fromLane="1" toLane="1" via=":237_4_0" tl="237" linkIndex="4" dir="s" state="o"/>
    <connection from="-276" to="286" fromLane="1" toLane="1" via=":237_5_0" tl="237" linkIndex="5" dir="l" state="o"/>
    <connection from="-286" to="276" fromLane="1" toLane="1" via=":237_6_0" tl="237" linkIndex="6" dir="r" state="o"/>
    <connection from="-286" to="254" fromLane="1" toLane="1" via=":237_7_0" tl="237" linkIndex="7" dir="s" state="o"/>
    <connection from="-286" to="-238" fromLane="1" toLane="1" via=":237_8_0" tl="237" linkIndex="8" dir="l" state="o"/>
    <connection from="-288" to="-244" fromLane="1" toLane="1" via=":243_2_0" dir="r" state="m"/>
    <connection from="-288" to="294" fromLane="1" toLane="1" via=":243_3_0" dir="l" state="m"/>
    <connection from="-294" to="288" fromLane="1" toLane="1" via=":243_4_0" dir="r" state="m"/>
    <connection from="-294" to="-244" fromLane="1" toLane="1" via=":243_5_0" dir="s" state="M"/>
    <connection from="-3" to="5" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="-3" to="71" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="R" state="o"/>
    <connection from="-3" to="17" fromLane="1" toLane="1" via=":1_2_0" tl="1" linkIndex="2" dir="s" state="o"/>
    <connection from="-404" to="440" fromLane="1" toLane="1" via=":253_9_0" tl="253" linkIndex="9" dir="r" state="o"/>
    <connection from="-404" to="-254" fromLane="1" toLane="1" via=":253_10_0" tl="253" linkIndex="10" dir="s" state="o"/>
    <connection from="-404" to="410" fromLane="1" toLane="1" via=":253_11_0" tl="253" linkIndex="11" dir="l" state="o"/>
    <connection from="-410" to="404" fromLane="1" toLane="1" via=":253_0_0" tl="253" linkIndex="0" dir="r" state="o"/>
    <connection from="-410" to="440" fromLane="1" toLane="1" via=":253_1_0" tl="253" linkIndex="1" dir="s" state="o"/>
    <connection from="-410" to="-254" fromLane="1" toLane="1" via=":253_2_0" tl="253" linkIndex="2" dir="l" state="o"/>
    <connection from="-440" to="-254" fromLane="1" toLane="1" via=":253_6_0" tl="253" linkIndex="6" dir="r" state="o"/>
    <connection from="-440" to="410" fromLane="1" toLane="1" via=":253_7_0" tl="253" linkIndex="7" dir="s" state="o"/>
    <connection from="-440" to="404" fromLane="1" toLane="1" via=":253_8_0" tl="253" linkIndex="8" dir="l" state="o"/>
    <connection from="-444" to="464" fromLane="1" toLane="1" via=":287_2_0" dir="r" state="m"/>
    <connection from="-444" to="-288" fromLane="1" toLane="1" via=":287_3_0" dir="l" state="m"/>
    <connection from="-464" to="-288" fromLane="1" toLane="1" via=":287_0_0" dir="s" state="M"/>
    <connection from="-464" to="444" fromLane="1" toLane="1" via=":287_1_0" dir="l" state="m"/>
    <connection from="-5" to="71" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="r" state="o"/>
    <connection from="-5" to="17" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="R" state="o"/>
    <connection from="-5" to="3" fromLane="1" toLane="1" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="-571" to="-94" fromLane="1" toLane="1" via=":93_1_0" dir="r" state="m"/>
    <connection from="-71" to="17" fromLane="1" toLane="1" via=":1_6_0" tl="1" linkIndex="6" dir="r" state="o"/>
    <connection from="-71" to="3" fromLane="1" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="s" state="o"/>
    <connection from="-71" to="5" fromLane="1" toLane="1" via=":1_8_0" tl="1" linkIndex="8" dir="l" state="o"/>
    <connection from="-88" to="-71" fromLane="1" toLane="1" via=":70_1_0" dir="s" state="M"/>
    <connection from="-94" to="114" fromLane="1" toLane="1" via=":87_12_0" tl="87" linkIndex="12" dir="r" state="o"/>
    <connection from="-94" to="96" fromLane="1" toLane="1" via=":87_13_0" tl="87" linkIndex="13" dir="s" state="o"/>
    <connection from="-94" to="-88" fromLane="1" toLane="1" via=":87_14_0" tl="87" linkIndex="14" dir="L" state="o"/>
    <connection from="-94" to="204" fromLane="1" toLane="1" via=":87_15_0" tl="87" linkIndex="15" dir="l" state="o"/>
    <connection from="-96" to="-88" fromLane="1" toLane="1" via=":87_4_0" tl="87" linkIndex="4" dir="r" state="o"/>
    <connection from="-96" to="204" fromLane="1" toLane="1" via=":87_5_0" tl="87" linkIndex="5" dir="R" state="o"/>
    <connection from="-96" to="94" fromLane="1" toLane="1" via=":87_6_0" tl="87" linkIndex="6" dir="s" state="o"/>
    <connection from="-96" to="114" fromLane="1" toLane="1" via=":87_7_0" tl="87" linkIndex="7" dir="l" state="o"/>
    <connection from="114" to="215" fromLane="1" toLane="1" via=":113_1_0" dir="l" state="m"/>
    <connection from="17" to="211" fromLane="1" toLane="1" via=":16_1_0" dir="s" state="M"/>
    <connection from="211" to="-215" fromLane="1" toLane="1" via=":210_0_0" dir="r" state="m"/>
    <connection from="211" to="226" fromLane="1" toLane="1" via=":210_1_0" dir="l" state="m"/>
    <connection from="215" to="226" fromLane="1" toLane="1" via=":210_4_0" dir="r" state="m"/>
    <connection from="215" to="-211" fromLane="1" toLane="1" via=":210_5_0" dir="l" state="m"/>
    <connection from="226" to="244" fromLane="1" toLane="1" via=":225_4_0" dir="r" state="m"/>
    <connection from="226" to="238" fromLane="1" toLane="1" via=":225_5_0" dir="l" state="m"/>
    <connection from="238" to="286" fromLane="1" toLane="1" via=":237_9_0" tl="237" linkIndex="9" dir="r" state="o"/>
    <connection from="238" to="276" fromLane="1" toLane="1" via=":237_10_0" tl="237" linkIndex="10" dir="s" state="o"/>
    <connection from="238" to="254" fromLane="1" toLane="1" via=":237_11_0" tl="237" linkIndex="11" dir="l" state="o"/>
    <connection from="244" to="294" fromLane="1" toLane="1" via=":243_0_0" dir="s" state="M"/>
    <connection from="244" to="288" fromLane="1" toLane="1" via=":243_1_0" dir="l" state="m"/>
    <connection from="254" to="410" fromLane="1" toLane="1" via=":253_3_0" tl="253" linkIndex="3" dir="r" state="o"/>
    <connection from="254" to="404" fromLane="1" toLane="1" via=":253_4_0" tl="253" linkIndex="4" dir="s" state="o"/>
    <connection from="254" to="440" fromLane="1" toLane="1" via=":253_5_0" tl="253" linkIndex="5" dir="l" state="o"/>
    <connection from="288" to="444" fromLane="1" toLane="1" via=":287_4_0" dir="r" state="m"/>
    <connection from="288" to="464" fromLane="1" toLane="1" via=":287_5_0" dir="s" state="M"/>
    <connection from="71" to="88" fromLane="1" toLane="1" via=":70_0_0" dir="s" state="M"/>
    <connection from="88" to="204" fromLane="1" toLane="1" via=":87_0_0" tl="87" linkIndex="0" dir="r" state="o"/>
    <connection from="88" to="94" fromLane="1" toLane="1" via=":87_1_0" tl="87" linkIndex="1" dir="R" state="o"/>
    <connection from="88" to="114" fromLane="1" toLane="1" via=":87_2_0" tl="87" linkIndex="2" dir="s" state="o"/>
    <connection from="88" to="96" fromLane="1" toLane="1" via=":87_3_0" tl="87" linkIndex="3" dir="l" state="o"/>
    <connection from="94" to="571" fromLane="1" toLane="1" via=":93_0_0" dir="l" state="M"/>

    <connection from=":1_0" to="5" fromLane="0" toLane="1" via=":1_12_0" dir="r" state="m"/>
    <connection from=":1_12" to="5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="71" fromLane="0" toLane="1" via=":1_13_0" dir="R" state="m"/>
    <connection from=":1_13" to="71" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_2" to="17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_3" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_4" to="5" fromLane="0" toLane="1" via=":1_14_0" dir="L" state="m"/>
    <connection from=":1_14" to="5" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":1_5" to="71" fromLane="0" toLane="1" via=":1_15_0" dir="l" state="m"/>
    <connection from=":1_15" to="71" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_6" to="17" fromLane="0" toLane="1" via=":1_16_0" dir="r" state="m"/>
    <connection from=":1_16" to="17" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_7" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_8" to="5" fromLane="0" toLane="1" via=":1_17_0" dir="l" state="m"/>
    <connection from=":1_17" to="5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_9" to="71" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="71" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_10" to="17" fromLane="0" toLane="1" via=":1_19_0" dir="R" state="m"/>
    <connection from=":1_19" to="17" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1_11" to="3" fromLane="0" toLane="1" via=":1_20_0" dir="l" state="m"/>
    <connection from=":1_20" to="3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":113_0" to="-114" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":113_1" to="215" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_0" to="-17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_1" to="211" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":210_0" to="-215" fromLane="0" toLane="1" via=":210_6_0" dir="r" state="m"/>
    <connection from=":210_6" to="-215" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":210_1" to="226" fromLane="0" toLane="1" via=":210_7_0" dir="l" state="m"/>
    <connection from=":210_7" to="226" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":210_2" to="-211" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":210_3" to="-215" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":210_4" to="226" fromLane="0" toLane="1" via=":210_8_0" dir="r" state="m"/>
    <connection from=":210_8" to="226" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":210_5" to="-211" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":225_0" to="-226" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":225_1" to="244" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":225_2" to="238" fromLane="0" toLane="1" via=":225_6_0" dir="r" state="m"/>
    <connection from=":225_6" to="238" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_3" to="-226" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":225_4" to="244" fromLane="0" toLane="1" via=":225_7_0" dir="r" state="m"/>
    <connection from=":225_7" to="244" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":225_5" to="238" fromLane="0" toLane="1" via=":225_8_0" dir="l" state="m"/>
    <connection from=":225_8" to="238" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":237_0" to="-238" fromLane="0" toLane="1" via=":237_12_0" dir="r" state="m"/>
    <connection from=":237_12" to="-238" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":237_1" to="286" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":237_2" to="276" fromLane="0" toLane="1" via=":237_13_0" dir="l" state="m"/>
    <connection from=":237_13" to="276" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":237_3" to="254" fromLane="0" toLane="1" via=":237_14_0" dir="r" state="m"/>
    <connection from=":237_14" to="254" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":237_4" to="-238" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":237_5" to="286" fromLane="0" toLane="1" via=":237_15_0" dir="l" state="m"/>
    <connection from=":237_15" to="286" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":237_6" to="276" fromLane="0" toLane="1" via=":237_16_0" dir="r" state="m"/>
    <connection from=":237_16" to="276" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":237_7" to="254" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":237_8" to="-238" fromLane="0" toLane="1" via=":237_17_0" dir="l" state="m"/>
    <connection from=":237_17" to="-238" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":237_9" to="286" fromLane="0" toLane="1" via=":237_18_0" dir="r" state="m"/>
    <connection from=":237_18" to="286" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":237_10" to="276" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":237_11" to="254" fromLane="0" toLane="1" via=":237_19_0" dir="l" state="m"/>
    <connection from=":237_19" to="254" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":243_0" to="294" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":243_1" to="288" fromLane="0" toLane="1" via=":243_6_0" dir="l" state="m"/>
    <connection from=":243_6" to="288" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":243_2" to="-244" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":243_3" to="294" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":243_4" to="288" fromLane="0" toLane="1" via=":243_7_0" dir="r" state="m"/>
    <connection from=":243_7" to="288" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":243_5" to="-244" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":253_0" to="404" fromLane="0" toLane="1" via=":253_12_0" dir="r" state="m"/>
    <connection from=":253_12" to="404" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":253_1" to="440" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":253_2" to="-254" fromLane="0" toLane="1" via=":253_13_0" dir="l" state="m"/>
    <connection from=":253_13" to="-254" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":253_3" to="410" fromLane="0" toLane="1" via=":253_14_0" dir="r" state="m"/>
    <connection from=":253_14" to="410" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":253_4" to="404" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":253_5" to="440" fromLane="0" toLane="1" via=":253_15_0" dir="l" state="m"/>
    <connection from=":253_15" to="440" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":253_6" to="-254" fromLane="0" toLane="1" via=":253_16_0" dir="r" state="m"/>
    <connection from=":253_16" to="-254" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":253_7" to="410" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":253_8" to="404" fromLane="0" toLane="1" via=":253_17_0" dir="l" state="m"/>
    <connection from=":253_17" to="404" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":253_9" to="440" fromLane="0" toLane="1" via=":253_18_0" dir="r" state="m"/>
    <connection from=":253_18" to="440" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":253_10" to="-254" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":253_11" to="410" fromLane="0" toLane="1" via=":253_19_0" dir="l" state="m"/>
    <connection from=":253_19" to="410" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":287_0" to="-288" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":287_1" to="444" fromLane="0" toLane="1" via=":287_6_0" dir="l" state="m"/>
    <connection from=":287_6" to="444" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":287_2" to="464" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":287_3" to="-288" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":287_4" to="444" fromLane="0" toLane="1" via=":287_7_0" dir="r" state="m"/>
    <connection from=":287_7" to="444" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":287_5" to="464" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70_0" to="88" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70_1" to="-71" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_0" to="204" fromLane="0" toLane="1" via=":87_20_0" dir="r" state="m"/>
    <connection from=":87_20" to="204" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_1" to="94" fromLane="0" toLane="1" via=":87_21_0" dir="R" state="m"/>
    <connection from=":87_21" to="94" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":87_2" to="114" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_3" to="96" fromLane="0" toLane="1" via=":87_22_0" dir="l" state="m"/>
    <connection from=":87_22" to="96" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":87_4" to="-88" fromLane="0" toLane="1" via=":87_23_0" dir="r" state="m"/>
    <connection from=":87_23" to="-88" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_5" to="204" fromLane="0" toLane="1" via=":87_24_0" dir="R" state="m"/>
    <connection from=":87_24" to="204" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":87_6" to="94" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_7" to="114" fromLane="0" toLane="1" via=":87_25_0" dir="l" state="m"/>
    <connection from=":87_25" to="114" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":87_8" to="96" fromLane="0" toLane="1" via=":87_26_0" dir="r" state="m"/>
    <connection from=":87_26" to="96" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_9" to="-88" fromLane="0" toLane="1" via=":87_27_0" dir="R" state="m"/>
    <connection from=":87_27" to="-88" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":87_10" to="204" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_11" to="94" fromLane="0" toLane="1" via=":87_28_0" dir="l" state="m"/>
    <connection from=":87_28" to="94" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":87_12" to="114" fromLane="0" toLane="1" via=":87_29_0" dir="r" state="m"/>
    <connection from=":87_29" to="114" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_13" to="96" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_14" to="-88" fromLane="0" toLane="1" via=":87_30_0" dir="L" state="m"/>
    <connection from=":87_30" to="-88" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":87_15" to="204" fromLane="0" toLane="1" via=":87_31_0" dir="l" state="m"/>
    <connection from=":87_31" to="204" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":87_16" to="94" fromLane="0" toLane="1" via=":87_32_0" dir="r" state="m"/>
    <connection from=":87_32" to="94" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":87_17" to="114" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":87_18" to="96" fromLane="0" toLane="1" via=":87_33_0" dir="L" state="m"/>
    <connection from=":87_33" to="96" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":87_19" to="-88" fromLane="0" toLane="1" via=":87_34_0" dir="l" state="m"/>
    <connection from=":87_34" to="-88" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":93_0" to="571" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":93_1" to="-94" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="15" dir="s" state="M"/>
    <connection from=":1_w0" to="5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-3" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="12" dir="s" state="M"/>
    <connection from=":1_w1" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-17" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="13" dir="s" state="M"/>
    <connection from=":1_w2" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="14" dir="s" state="M"/>
    <connection from=":1_w3" to="71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_c0" to=":113_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_w0" to="-114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-215" to=":113_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":113_w1" to=":113_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":113_w1" to="215" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="114" to=":113_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c0" to=":16_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w0" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-211" to=":16_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w1" to=":16_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w1" to="211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="17" to=":16_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":203_w0" to="-204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="204" to=":203_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c0" to=":210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c1" to=":210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_c2" to=":210_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w0" to=":210_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":210_w0" to="-215" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="211" to=":210_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w1" to=":210_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":210_w1" to="-211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-226" to=":210_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":210_w2" to=":210_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":210_w2" to="226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="215" to=":210_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c0" to=":225_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c1" to=":225_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_c2" to=":225_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w0" to=":225_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":225_w0" to="-226" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-238" to=":225_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w1" to=":225_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":225_w1" to="238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-244" to=":225_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":225_w2" to=":225_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":225_w2" to="244" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="226" to=":225_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c0" to=":237_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c1" to=":237_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c2" to=":237_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_c3" to=":237_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w0" to=":237_c3" fromLane="0" toLane="0" tl="237" linkIndex="15" dir="s" state="M"/>
    <connection from=":237_w0" to="-238" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-254" to=":237_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w1" to=":237_c0" fromLane="0" toLane="0" tl="237" linkIndex="12" dir="s" state="M"/>
    <connection from=":237_w1" to="254" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-276" to=":237_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w2" to=":237_c1" fromLane="0" toLane="0" tl="237" linkIndex="13" dir="s" state="M"/>
    <connection from=":237_w2" to="276" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-286" to=":237_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":237_w3" to=":237_c2" fromLane="0" toLane="0" tl="237" linkIndex="14" dir="s" state="M"/>
    <connection from=":237_w3" to="286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="238" to=":237_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":243_c0" to=":243_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":243_c1" to=":243_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":243_c2" to=":243_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":243_w0" to=":243_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":243_w0" to="294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="244" to=":243_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":243_w1" to=":243_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":243_w1" to="-244" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-288" to=":243_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":243_w2" to=":243_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":243_w2" to="288" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-294" to=":243_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_c0" to=":253_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_c1" to=":253_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_c2" to=":253_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_c3" to=":253_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_w0" to=":253_c3" fromLane="0" toLane="0" tl="253" linkIndex="15" dir="s" state="M"/>
    <connection from=":253_w0" to="404" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-410" to=":253_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_w1" to=":253_c0" fromLane="0" toLane="0" tl="253" linkIndex="12" dir="s" state="M"/>
    <connection from=":253_w1" to="410" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="254" to=":253_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_w2" to=":253_c1" fromLane="0" toLane="0" tl="253" linkIndex="13" dir="s" state="M"/>
    <connection from=":253_w2" to="-254" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-440" to=":253_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":253_w3" to=":253_c2" fromLane="0" toLane="0" tl="253" linkIndex="14" dir="s" state="M"/>
    <connection from=":253_w3" to="440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-404" to=":253_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":275_w0" to="-276" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="276" to=":275_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":285_w0" to="-286" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="286" to=":285_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287_c0" to=":287_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287_c1" to=":287_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287_c2" to=":287_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287_w0" to=":287_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":287_w0" to="-288" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-464" to=":287_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287_w1" to=":287_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":287_w1" to="464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-444" to=":287_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287_w2" to=":287_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":287_w2" to="444" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="288" to=":287_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293_w0" to="-294" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="294" to=":293_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to="-5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":403_w0" to="-404" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="404" to=":403_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":409_w0" to="-410" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="410" to=":409_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":439_w0" to="-440" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="440" to=":439_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":443_w0" to="-444" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="444" to=":443_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":463_w0" to="-464" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="464" to=":463_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":570_w0" to="-571" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="571" to=":570_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_c0" to=":70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_w0" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="71" to=":70_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_w1" to=":70_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70_w1" to="-71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-88" to=":70_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c0" to=":87_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c1" to=":87_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c2" to=":87_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c3" to=":87_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_c4" to=":87_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w0" to=":87_c4" fromLane="0" toLane="0" tl="87" linkIndex="24" dir="s" state="M"/>
    <connection from=":87_w0" to="204" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="88" to=":87_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w1" to=":87_c0" fromLane="0" toLane="0" tl="87" linkIndex="20" dir="s" state="M"/>
    <connection from=":87_w1" to="-88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-96" to=":87_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w2" to=":87_c1" fromLane="0" toLane="0" tl="87" linkIndex="21" dir="s" state="M"/>
    <connection from=":87_w2" to="96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-114" to=":87_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w3" to=":87_c2" fromLane="0" toLane="0" tl="87" linkIndex="22" dir="s" state="M"/>
    <connection from=":87_w3" to="114" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-94" to=":87_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_w4" to=":87_c3" fromLane="0" toLane="0" tl="87" linkIndex="23" dir="s" state="M"/>
    <connection from=":87_w4" to="94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-204" to=":87_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_c0" to=":93_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_w0" to="571" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="94" to=":93_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":93_w1" to=":93_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":93_w1" to="-94" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-571" to=":93_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":95_w0" to="-96" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="96" to=":95_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
