<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T12:57:49.969723+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="bus_stop.nod.xml"/>
        <edge-files value="bus_stop.edg.xml"/>
        <connection-files value="bus_stop.con.xml"/>
    </input>

    <output>
        <output-file value="bus_stop.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.cycle.time value="50"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <crossings.guess value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-150.00,150.00,200.00" origBoundary="-200.00,-150.00,150.00,200.00" projParameter="!"/>

    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-1.60,7.20 -1.95,4.75 -3.00,3.00 -3.20,2.88"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="-1.60,7.20 -1.60,-7.20"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="-1.60,7.20 -0.89,3.56"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-3.20,2.88 -4.75,1.95 -7.20,1.60"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="-0.89,3.56 -0.85,3.35 1.40,0.60 5.15,-1.05 10.40,-1.60"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" width="3.20" shape="10.40,1.60 6.55,1.95 3.80,3.00 3.61,3.20"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.60" width="3.20" shape="10.40,1.60 -7.20,1.60"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="8.67" length="5.56" width="3.20" shape="10.40,1.60 5.15,1.05 4.89,0.94"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" width="3.20" shape="3.61,3.20 2.15,4.75 1.60,7.20"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="8.67" length="11.29" width="3.20" shape="4.89,0.94 1.40,-0.60 -0.85,-3.35 -1.60,-7.20"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="7.33" length="7.70" width="3.20" shape="1.60,-7.20 2.15,-4.75 3.80,-3.00 6.40,-2.01"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" allow="bus" speed="13.89" length="14.63" width="3.20" shape="1.60,-7.20 2.10,-2.88 3.20,0.00 4.30,2.88 4.80,7.20"/>
        <lane id=":J_7_1" index="1" disallow="pedestrian" speed="13.89" length="14.63" width="3.20" shape="1.60,-7.20 1.60,7.20"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="1.60,-7.20 1.05,-3.35 0.96,-3.20"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="7.33" length="4.03" width="3.20" shape="6.40,-2.01 6.55,-1.95 10.40,-1.60"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="0.96,-3.20 -0.60,-0.60 -3.35,1.05 -7.20,1.60"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" width="3.20" shape="-7.20,-1.60 -4.75,-1.95 -3.00,-3.00 -2.88,-3.20"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="13.89" length="17.60" width="3.20" shape="-7.20,-1.60 10.40,-1.60"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" width="3.20" shape="-7.20,-1.60 -3.35,-1.05 -3.20,-0.96"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" width="3.20" shape="-2.88,-3.20 -1.95,-4.75 -1.60,-7.20"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" width="3.20" shape="-3.20,-0.96 -0.60,0.60 1.05,3.35 1.60,7.20"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="n_out1 n_in1">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.60" width="4.00" shape="6.40,5.20 -3.20,5.20" outlineShape="6.50,7.20 -3.30,7.20 -7.20,3.20 -7.20,5.20 -5.20,7.20 -3.40,7.20 -7.20,3.20 10.40,3.20 9.18,3.31 8.18,3.64 7.40,4.20 6.84,4.98 6.51,5.98"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="e_out e_in">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="8.40,-3.20 8.40,3.20" outlineShape="10.40,-3.20 10.40,3.20 6.40,7.20 8.40,7.20 10.40,5.20 10.40,3.20 6.40,7.20 6.40,-3.64 8.20,-3.31"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="s_out s_in">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,-5.20 3.20,-5.20" outlineShape="-3.20,-7.20 3.30,-7.20 3.20,-7.20 3.40,-5.98 4.00,-4.98 5.00,-4.20 5.52,-4.00 3.20,-3.20 -3.20,-3.20 -5.31,-3.53 -4.98,-3.64 -4.20,-4.20 -3.64,-4.98 -3.31,-5.98"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="w_out1 w_in1">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-5.20,3.20 -5.20,-3.20" outlineShape="-7.20,3.30 -7.20,-3.30 -5.98,-3.31 -4.98,-3.64 -4.20,-4.20 -3.64,-4.98 -3.53,-5.31 -3.20,-3.20 -3.20,3.20 -7.20,3.40 -7.20,5.20 -5.20,7.20 -3.20,7.20 -3.31,5.98 -3.53,5.31"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-7.20,3.20 -7.20,5.20 -5.20,7.20 -3.20,7.20 -3.31,5.98 -3.64,4.98 -4.20,4.20 -4.98,3.64 -5.98,3.31"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="6.40,7.20 8.40,7.20 10.40,5.20 10.40,3.20 9.18,3.31 8.18,3.64 7.40,4.20 6.84,4.98 6.51,5.98"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="10.40,-3.20 10.40,-5.20 5.20,-7.20 3.20,-7.20 3.40,-5.98 4.00,-4.98 5.00,-4.20 6.40,-3.64 8.20,-3.31"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="-3.20,-7.20 -5.20,-7.20 -7.20,-5.20 -7.20,-3.20 -5.98,-3.31 -4.98,-3.64 -4.20,-4.20 -3.64,-4.98 -3.31,-5.98"/>
    </edge>
    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="150.00,3.20 150.00,5.20 150.00,-5.20 150.00,-3.20"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.00" width="3.20" shape="-1.60,104.00 -1.60,96.00"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" allow="bus" speed="13.89" length="8.40" width="3.20" shape="4.80,96.00 4.30,98.46 3.20,100.00 2.10,101.54 1.60,104.00"/>
        <lane id=":n1_1_1" index="1" disallow="pedestrian" speed="13.89" length="8.40" width="3.20" shape="1.60,96.00 1.60,104.00"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n_out2 n_in2">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,102.00 -3.20,102.00" outlineShape="3.20,104.00 -3.20,104.00 -3.20,100.00 4.80,100.00 4.03,100.97 3.44,102.21"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.44" width="4.00" shape="-3.20,96.00 -5.20,96.00 -5.20,104.00 -3.20,104.00 -3.20,100.00"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.06" width="4.00" shape="3.20,104.00 5.20,104.00 8.40,96.00 6.40,96.00 6.16,97.79 5.57,99.03 4.80,100.00 4.03,100.97 3.44,102.21"/>
    </edge>
    <edge id=":n2_w0" function="walkingarea">
        <lane id=":n2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-3.20,200.00 -5.20,200.00 5.20,200.00 3.20,200.00"/>
    </edge>
    <edge id=":s_w0" function="walkingarea">
        <lane id=":s_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3.20,-150.00 5.20,-150.00 -5.20,-150.00 -3.20,-150.00"/>
    </edge>
    <edge id=":w0_w0" function="walkingarea">
        <lane id=":w0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-200.00,-3.20 -200.00,-5.20 -200.00,5.20 -200.00,3.20"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-98.00,1.60 -102.00,1.60"/>
    </edge>
    <edge id=":w1_1" function="internal">
        <lane id=":w1_1_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-102.00,-1.60 -98.00,-1.60"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w_in1 w_out1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-100.00,-3.20 -100.00,3.20" outlineShape="-98.00,-3.20 -98.00,3.20 -102.00,5.20 -98.00,5.20 -98.00,3.20 -102.00,3.20 -102.00,-3.20"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-102.00,3.20 -102.00,5.20 -98.00,5.20 -98.00,3.20 -102.00,3.20"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-102.00,-3.20 -98.00,-3.20 -98.00,-5.20 -102.00,-5.20 -102.00,-3.20"/>
    </edge>

    <edge id="e_in" from="e" to="J" priority="1">
        <lane id="e_in_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="150.00,4.20 10.40,4.20"/>
        <lane id="e_in_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="150.00,1.60 10.40,1.60"/>
    </edge>
    <edge id="e_out" from="J" to="e" priority="1">
        <lane id="e_out_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="10.40,-4.20 150.00,-4.20"/>
        <lane id="e_out_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="10.40,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="n_in1" from="n1" to="J" priority="1">
        <lane id="n_in1_0" index="0" allow="pedestrian" speed="13.89" length="88.80" width="2.00" shape="-4.20,96.00 -4.20,7.20"/>
        <lane id="n_in1_1" index="1" disallow="pedestrian" speed="13.89" length="88.80" width="3.20" shape="-1.60,96.00 -1.60,7.20"/>
    </edge>
    <edge id="n_in2" from="n2" to="n1" priority="1">
        <lane id="n_in2_0" index="0" allow="pedestrian" speed="13.89" length="96.00" width="2.00" shape="-4.20,200.00 -4.20,104.00"/>
        <lane id="n_in2_1" index="1" disallow="pedestrian" speed="13.89" length="96.00" width="3.20" shape="-1.60,200.00 -1.60,104.00"/>
    </edge>
    <edge id="n_out1" from="J" to="n1" priority="1">
        <lane id="n_out1_0" index="0" allow="pedestrian" speed="13.89" length="88.80" width="2.00" shape="7.40,7.20 7.40,96.00"/>
        <lane id="n_out1_1" index="1" allow="bus" speed="13.89" length="88.80" width="3.20" shape="4.80,7.20 4.80,96.00"/>
        <lane id="n_out1_2" index="2" disallow="pedestrian" speed="13.89" length="88.80" width="3.20" shape="1.60,7.20 1.60,96.00"/>
    </edge>
    <edge id="n_out2" from="n1" to="n2" priority="1">
        <lane id="n_out2_0" index="0" allow="pedestrian" speed="13.89" length="96.00" width="2.00" shape="4.20,104.00 4.20,200.00"/>
        <lane id="n_out2_1" index="1" disallow="pedestrian" speed="13.89" length="96.00" width="3.20" shape="1.60,104.00 1.60,200.00"/>
    </edge>
    <edge id="s_in" from="s" to="J" priority="1">
        <lane id="s_in_0" index="0" allow="pedestrian" speed="13.89" length="142.80" width="2.00" shape="4.20,-150.00 4.20,-7.20"/>
        <lane id="s_in_1" index="1" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="1.60,-150.00 1.60,-7.20"/>
    </edge>
    <edge id="s_out" from="J" to="s" priority="1">
        <lane id="s_out_0" index="0" allow="pedestrian" speed="13.89" length="142.80" width="2.00" shape="-4.20,-7.20 -4.20,-150.00"/>
        <lane id="s_out_1" index="1" disallow="pedestrian" speed="13.89" length="142.80" width="3.20" shape="-1.60,-7.20 -1.60,-150.00"/>
    </edge>
    <edge id="w_in0" from="w0" to="w1" priority="1">
        <lane id="w_in0_0" index="0" allow="pedestrian" speed="13.89" length="98.00" width="2.00" shape="-200.00,-4.20 -102.00,-4.20"/>
        <lane id="w_in0_1" index="1" disallow="pedestrian" speed="13.89" length="98.00" width="3.20" shape="-200.00,-1.60 -102.00,-1.60"/>
    </edge>
    <edge id="w_in1" from="w1" to="J" priority="1">
        <lane id="w_in1_0" index="0" allow="pedestrian" speed="13.89" length="90.80" width="2.00" shape="-98.00,-4.20 -7.20,-4.20"/>
        <lane id="w_in1_1" index="1" disallow="pedestrian" speed="13.89" length="90.80" width="3.20" shape="-98.00,-1.60 -7.20,-1.60"/>
    </edge>
    <edge id="w_out0" from="w1" to="w0" priority="1">
        <lane id="w_out0_0" index="0" allow="pedestrian" speed="13.89" length="98.00" width="2.00" shape="-102.00,4.20 -200.00,4.20"/>
        <lane id="w_out0_1" index="1" disallow="pedestrian" speed="13.89" length="98.00" width="3.20" shape="-102.00,1.60 -200.00,1.60"/>
    </edge>
    <edge id="w_out1" from="J" to="w1" priority="1">
        <lane id="w_out1_0" index="0" allow="pedestrian" speed="13.89" length="90.80" width="2.00" shape="-7.20,4.20 -98.00,4.20"/>
        <lane id="w_out1_1" index="1" disallow="pedestrian" speed="13.89" length="90.80" width="3.20" shape="-7.20,1.60 -98.00,1.60"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="17" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyyrrrrrrr"/>
        <phase duration="17" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="n_in1_0 n_in1_1 e_in_0 e_in_1 s_in_0 s_in_1 w_in1_0 w_in1_1 :J_w1_0 :J_w2_0 :J_w3_0 :J_w0_0" intLanes=":J_13_0 :J_1_0 :J_14_0 :J_15_0 :J_4_0 :J_16_0 :J_17_0 :J_7_0 :J_7_1 :J_18_0 :J_19_0 :J_11_0 :J_20_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0" shape="-5.20,7.20 8.40,7.20 8.62,6.09 8.90,5.70 9.29,5.42 9.79,5.26 10.40,5.20 10.40,-5.20 7.51,-5.42 6.50,-5.70 5.78,-6.09 5.34,-6.59 5.20,-7.20 -5.20,-7.20 -5.42,-6.09 -5.70,-5.70 -6.09,-5.42 -6.59,-5.26 -7.20,-5.20 -7.20,5.20 -6.09,5.42 -5.70,5.70 -5.42,6.09 -5.26,6.59">
        <request index="0"  response="10010000000000000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011010000100000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111001111100000" foes="00111101111110000" cont="1"/>
        <request index="3"  response="00110000110000000" foes="00111000110000000" cont="1"/>
        <request index="4"  response="10100001110000111" foes="10101001110000111" cont="0"/>
        <request index="5"  response="01101111110000110" foes="01101111110000110" cont="1"/>
        <request index="6"  response="01100000000000000" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010000000101000" foes="01010100000111100" cont="0"/>
        <request index="8"  response="01011000000101000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001000000100011" foes="11001100000110111" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111100110" cont="0"/>
        <request index="12" response="10010001110011110" foes="10010001110111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="e" type="dead_end" x="150.00" y="0.00" incLanes="e_out_0 e_out_1" intLanes="" shape="150.00,0.00 150.00,-5.20 150.00,0.00"/>
    <junction id="n1" type="priority" x="0.00" y="100.00" incLanes="n_in2_0 n_in2_1 n_out1_0 n_out1_1 n_out1_2 :n1_w1_0" intLanes=":n1_0_0 :n1_1_0 :n1_1_1 :n1_c0_0" shape="-5.20,104.00 5.20,104.00 6.03,100.97 7.57,99.03 8.16,97.79 8.40,96.00 -5.20,96.00">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="1010" cont="0"/>
        <request index="3" response="0111" foes="0111" cont="0"/>
    </junction>
    <junction id="n2" type="dead_end" x="0.00" y="200.00" incLanes="n_out2_0 n_out2_1" intLanes="" shape="0.00,200.00 5.20,200.00 0.00,200.00"/>
    <junction id="s" type="dead_end" x="0.00" y="-150.00" incLanes="s_out_0 s_out_1" intLanes="" shape="0.00,-150.00 -5.20,-150.00 0.00,-150.00"/>
    <junction id="w0" type="dead_end" x="-200.00" y="0.00" incLanes="w_out0_0 w_out0_1" intLanes="" shape="-200.00,0.00 -200.00,5.20 -200.00,0.00"/>
    <junction id="w1" type="priority" x="-100.00" y="0.00" incLanes="w_out1_0 w_out1_1 w_in0_0 w_in0_1 :w1_w1_0" intLanes=":w1_0_0 :w1_1_0 :w1_c0_0" shape="-98.00,5.20 -98.00,-5.20 -102.00,-5.20 -102.00,5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <junction id=":J_13_0" type="internal" x="-3.20" y="2.88" incLanes=":J_0_0" intLanes=":J_4_0 :J_9_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_14_0" type="internal" x="-0.89" y="3.56" incLanes=":J_2_0 s_in_1" intLanes=":J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_7_1 :J_11_0 :J_12_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_15_0" type="internal" x="3.61" y="3.20" incLanes=":J_3_0" intLanes=":J_7_0 :J_7_1 :J_12_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_16_0" type="internal" x="4.89" y="0.94" incLanes=":J_5_0 w_in1_1" intLanes=":J_1_0 :J_2_0 :J_7_0 :J_7_1 :J_9_0 :J_10_0 :J_11_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_17_0" type="internal" x="6.40" y="-2.01" incLanes=":J_6_0" intLanes=":J_2_0 :J_11_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_18_0" type="internal" x="0.96" y="-3.20" incLanes=":J_9_0 n_in1_1" intLanes=":J_0_0 :J_1_0 :J_4_0 :J_5_0 :J_11_0 :J_12_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_19_0" type="internal" x="-2.88" y="-3.20" incLanes=":J_10_0" intLanes=":J_1_0 :J_5_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_20_0" type="internal" x="-3.20" y="-0.96" incLanes=":J_12_0 e_in_1" intLanes=":J_1_0 :J_2_0 :J_3_0 :J_4_0 :J_7_0 :J_7_1 :J_9_0 :J_c0_0 :J_c3_0"/>

    <connection from="e_in" to="n_out1" fromLane="1" toLane="2" via=":J_3_0" tl="J" linkIndex="3" dir="r" state="o"/>
    <connection from="e_in" to="w_out1" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="s" state="o"/>
    <connection from="e_in" to="s_out" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="l" state="o"/>
    <connection from="n_in1" to="w_out1" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="n_in1" to="s_out" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="s" state="o"/>
    <connection from="n_in1" to="e_out" fromLane="1" toLane="1" via=":J_2_0" tl="J" linkIndex="2" dir="l" state="o"/>
    <connection from="n_in2" to="n_in1" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="M"/>
    <connection from="n_out1" to="n_out2" fromLane="1" toLane="1" via=":n1_1_0" dir="s" state="m"/>
    <connection from="n_out1" to="n_out2" fromLane="2" toLane="1" via=":n1_1_1" dir="s" state="M"/>
    <connection from="s_in" to="e_out" fromLane="1" toLane="1" via=":J_6_0" tl="J" linkIndex="6" dir="r" state="o"/>
    <connection from="s_in" to="n_out1" fromLane="1" toLane="1" via=":J_7_0" tl="J" linkIndex="7" dir="s" state="o"/>
    <connection from="s_in" to="n_out1" fromLane="1" toLane="2" via=":J_7_1" tl="J" linkIndex="8" dir="s" state="o"/>
    <connection from="s_in" to="w_out1" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="l" state="o"/>
    <connection from="w_in0" to="w_in1" fromLane="1" toLane="1" via=":w1_1_0" dir="s" state="M"/>
    <connection from="w_in1" to="s_out" fromLane="1" toLane="1" via=":J_10_0" tl="J" linkIndex="10" dir="r" state="o"/>
    <connection from="w_in1" to="e_out" fromLane="1" toLane="1" via=":J_11_0" tl="J" linkIndex="11" dir="s" state="o"/>
    <connection from="w_in1" to="n_out1" fromLane="1" toLane="2" via=":J_12_0" tl="J" linkIndex="12" dir="l" state="o"/>
    <connection from="w_out1" to="w_out0" fromLane="1" toLane="1" via=":w1_0_0" dir="s" state="M"/>

    <connection from=":J_0" to="w_out1" fromLane="0" toLane="1" via=":J_13_0" dir="r" state="m"/>
    <connection from=":J_13" to="w_out1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="s_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_2" to="e_out" fromLane="0" toLane="1" via=":J_14_0" dir="l" state="m"/>
    <connection from=":J_14" to="e_out" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_3" to="n_out1" fromLane="0" toLane="2" via=":J_15_0" dir="r" state="m"/>
    <connection from=":J_15" to="n_out1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":J_4" to="w_out1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_5" to="s_out" fromLane="0" toLane="1" via=":J_16_0" dir="l" state="m"/>
    <connection from=":J_16" to="s_out" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_6" to="e_out" fromLane="0" toLane="1" via=":J_17_0" dir="r" state="m"/>
    <connection from=":J_17" to="e_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_7" to="n_out1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_7" to="n_out1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J_9" to="w_out1" fromLane="0" toLane="1" via=":J_18_0" dir="l" state="m"/>
    <connection from=":J_18" to="w_out1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J_10" to="s_out" fromLane="0" toLane="1" via=":J_19_0" dir="r" state="m"/>
    <connection from=":J_19" to="s_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_11" to="e_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J_12" to="n_out1" fromLane="0" toLane="2" via=":J_20_0" dir="l" state="m"/>
    <connection from=":J_20" to="n_out1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":n1_0" to="n_in1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1" to="n_out2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1" to="n_out2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":w1_0" to="w_out0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_1" to="w_in1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="16" dir="s" state="M"/>
    <connection from=":J_w0" to="w_out1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_in1" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="13" dir="s" state="M"/>
    <connection from=":J_w1" to="n_out1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_in" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="14" dir="s" state="M"/>
    <connection from=":J_w2" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_in" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="15" dir="s" state="M"/>
    <connection from=":J_w3" to="s_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_in1" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w0" to="e_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_out" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c0" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to="n_in1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_in2" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to=":n1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w1" to="n_out2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_out1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w0" to="n_in2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_out2" to=":n2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w0" to="s_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_out" to=":s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w0_w0" to="w_in0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_out0" to=":w0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c0" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w0" to="w_out0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_out1" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w1" to=":w1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w1_w1" to="w_in1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_in0" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
