<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T03:10:42.464287+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="urban.nod.xml"/>
        <edge-files value="urban.edg.xml"/>
        <connection-files value="urban.con.xml"/>
    </input>

    <output>
        <output-file value="urban.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-100.00,-150.00,800.00,150.00" origBoundary="-100.00,-150.00,800.00,150.00" projParameter="!"/>

    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="800.00,6.40 800.00,8.40 800.00,-8.40 800.00,-6.40"/>
    </edge>
    <edge id=":j1_0" function="internal">
        <lane id=":j1_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="148.40,10.40 148.05,7.95 147.00,6.20 145.25,5.15 142.80,4.80"/>
    </edge>
    <edge id=":j1_1" function="internal">
        <lane id=":j1_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="148.40,10.40 148.40,-10.40"/>
    </edge>
    <edge id=":j1_2" function="internal">
        <lane id=":j1_2_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="148.40,10.40 148.95,5.15 150.60,1.40 153.35,-0.85 157.20,-1.60"/>
    </edge>
    <edge id=":j1_3" function="internal">
        <lane id=":j1_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="157.20,4.80 154.75,5.15 153.00,6.20 151.95,7.95 151.60,10.40"/>
    </edge>
    <edge id=":j1_4" function="internal">
        <lane id=":j1_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="157.20,4.80 142.80,4.80"/>
        <lane id=":j1_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="157.20,1.60 142.80,1.60"/>
    </edge>
    <edge id=":j1_6" function="internal">
        <lane id=":j1_6_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="157.20,1.60 153.35,0.85 150.60,-1.40 148.95,-5.15 148.40,-10.40"/>
    </edge>
    <edge id=":j1_7" function="internal">
        <lane id=":j1_7_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="151.60,-10.40 151.95,-7.95 153.00,-6.20 154.75,-5.15 157.20,-4.80"/>
    </edge>
    <edge id=":j1_8" function="internal">
        <lane id=":j1_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="151.60,-10.40 151.60,10.40"/>
    </edge>
    <edge id=":j1_9" function="internal">
        <lane id=":j1_9_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="151.60,-10.40 151.05,-5.15 149.40,-1.40 146.65,0.85 142.80,1.60"/>
    </edge>
    <edge id=":j1_10" function="internal">
        <lane id=":j1_10_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="142.80,-4.80 145.25,-5.15 147.00,-6.20 148.05,-7.95 148.40,-10.40"/>
    </edge>
    <edge id=":j1_11" function="internal">
        <lane id=":j1_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="142.80,-4.80 157.20,-4.80"/>
        <lane id=":j1_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="142.80,-1.60 157.20,-1.60"/>
    </edge>
    <edge id=":j1_13" function="internal">
        <lane id=":j1_13_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="142.80,-1.60 146.65,-0.85 149.40,1.40 151.05,5.15 151.60,10.40"/>
    </edge>
    <edge id=":j1_c0" function="crossing" crossingEdges="j1_m m_j1">
        <lane id=":j1_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="3.00" shape="155.70,-6.40 155.70,6.40" outlineShape="157.20,-6.50 157.20,6.50 155.98,6.51 154.98,6.84 154.20,7.40 154.20,-7.40 154.98,-6.84 155.98,-6.51"/>
    </edge>
    <edge id=":j1_c1" function="crossing" crossingEdges="j1_w w_j1">
        <lane id=":j1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="3.00" shape="144.30,6.40 144.30,-6.40" outlineShape="142.80,6.50 142.80,-6.50 144.02,-6.51 145.02,-6.84 145.80,-7.40 145.80,7.40 145.02,6.84 144.02,6.51"/>
    </edge>
    <edge id=":j1_w0" function="walkingarea">
        <lane id=":j1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="142.80,6.40 142.80,8.40 144.80,10.40 146.80,10.40 146.69,9.18 146.36,8.18 145.80,7.40 145.02,6.84 144.02,6.51"/>
    </edge>
    <edge id=":j1_w1" function="walkingarea">
        <lane id=":j1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="153.20,10.40 155.20,10.40 157.20,8.40 157.20,6.40 155.98,6.51 154.98,6.84 154.20,7.40 153.64,8.18 153.31,9.18"/>
    </edge>
    <edge id=":j1_w2" function="walkingarea">
        <lane id=":j1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="157.20,-6.40 157.20,-8.40 155.20,-10.40 153.20,-10.40 153.31,-9.18 153.64,-8.18 154.20,-7.40 154.98,-6.84 155.98,-6.51"/>
    </edge>
    <edge id=":j1_w3" function="walkingarea">
        <lane id=":j1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="146.80,-10.40 144.80,-10.40 142.80,-8.40 142.80,-6.40 144.02,-6.51 145.02,-6.84 145.80,-7.40 146.36,-8.18 146.69,-9.18"/>
    </edge>
    <edge id=":j2_0" function="internal">
        <lane id=":j2_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="448.40,10.40 448.05,7.95 447.00,6.20 445.25,5.15 442.80,4.80"/>
    </edge>
    <edge id=":j2_1" function="internal">
        <lane id=":j2_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="448.40,10.40 448.40,-10.40"/>
    </edge>
    <edge id=":j2_2" function="internal">
        <lane id=":j2_2_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="448.40,10.40 448.95,5.15 450.60,1.40 453.35,-0.85 457.20,-1.60"/>
    </edge>
    <edge id=":j2_3" function="internal">
        <lane id=":j2_3_0" index="0" disallow="pedestrian" speed="6.51" length="5.92" width="3.20" shape="457.20,4.80 454.75,5.15 453.00,6.20 452.28,7.40"/>
    </edge>
    <edge id=":j2_4" function="internal">
        <lane id=":j2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="457.20,4.80 442.80,4.80"/>
        <lane id=":j2_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="457.20,1.60 442.80,1.60"/>
    </edge>
    <edge id=":j2_6" function="internal">
        <lane id=":j2_6_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="457.20,1.60 453.56,0.89"/>
    </edge>
    <edge id=":j2_14" function="internal">
        <lane id=":j2_14_0" index="0" disallow="pedestrian" speed="6.51" length="3.12" width="3.20" shape="452.28,7.40 451.95,7.95 451.60,10.40"/>
    </edge>
    <edge id=":j2_15" function="internal">
        <lane id=":j2_15_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="453.56,0.89 453.35,0.85 450.60,-1.40 448.95,-5.15 448.40,-10.40"/>
    </edge>
    <edge id=":j2_7" function="internal">
        <lane id=":j2_7_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" width="3.20" shape="451.60,-10.40 451.95,-7.95 453.00,-6.20 454.75,-5.15 457.20,-4.80"/>
    </edge>
    <edge id=":j2_8" function="internal">
        <lane id=":j2_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.80" width="3.20" shape="451.60,-10.40 451.60,10.40"/>
    </edge>
    <edge id=":j2_9" function="internal">
        <lane id=":j2_9_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" width="3.20" shape="451.60,-10.40 451.05,-5.15 449.40,-1.40 446.65,0.85 442.80,1.60"/>
    </edge>
    <edge id=":j2_10" function="internal">
        <lane id=":j2_10_0" index="0" disallow="pedestrian" speed="6.51" length="5.92" width="3.20" shape="442.80,-4.80 445.25,-5.15 447.00,-6.20 447.72,-7.40"/>
    </edge>
    <edge id=":j2_11" function="internal">
        <lane id=":j2_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="442.80,-4.80 457.20,-4.80"/>
        <lane id=":j2_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.40" width="3.20" shape="442.80,-1.60 457.20,-1.60"/>
    </edge>
    <edge id=":j2_13" function="internal">
        <lane id=":j2_13_0" index="0" disallow="pedestrian" speed="8.67" length="3.71" width="3.20" shape="442.80,-1.60 446.44,-0.89"/>
    </edge>
    <edge id=":j2_16" function="internal">
        <lane id=":j2_16_0" index="0" disallow="pedestrian" speed="6.51" length="3.12" width="3.20" shape="447.72,-7.40 448.05,-7.95 448.40,-10.40"/>
    </edge>
    <edge id=":j2_17" function="internal">
        <lane id=":j2_17_0" index="0" disallow="pedestrian" speed="8.67" length="13.14" width="3.20" shape="446.44,-0.89 446.65,-0.85 449.40,1.40 451.05,5.15 451.60,10.40"/>
    </edge>
    <edge id=":j2_c0" function="crossing" crossingEdges="j2_n2 n2_j2">
        <lane id=":j2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="3.00" shape="453.20,8.90 446.80,8.90" outlineShape="453.20,10.40 446.80,10.40 446.69,9.18 446.36,8.18 445.80,7.40 454.20,7.40 453.64,8.18 453.31,9.18"/>
    </edge>
    <edge id=":j2_c1" function="crossing" crossingEdges="j2_s2 s2_j2">
        <lane id=":j2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="3.00" shape="446.80,-8.90 453.20,-8.90" outlineShape="446.80,-10.40 453.20,-10.40 453.31,-9.18 453.64,-8.18 454.20,-7.40 445.80,-7.40 446.36,-8.18 446.69,-9.18"/>
    </edge>
    <edge id=":j2_w0" function="walkingarea">
        <lane id=":j2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="442.80,6.40 442.80,8.40 444.80,10.40 446.80,10.40 446.69,9.18 446.36,8.18 445.80,7.40 445.02,6.84 444.02,6.51"/>
    </edge>
    <edge id=":j2_w1" function="walkingarea">
        <lane id=":j2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="453.20,10.40 455.20,10.40 457.20,8.40 457.20,6.40 455.98,6.51 454.98,6.84 454.20,7.40 453.64,8.18 453.31,9.18"/>
    </edge>
    <edge id=":j2_w2" function="walkingarea">
        <lane id=":j2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="457.20,-6.40 457.20,-8.40 455.20,-10.40 453.20,-10.40 453.31,-9.18 453.64,-8.18 454.20,-7.40 454.98,-6.84 455.98,-6.51"/>
    </edge>
    <edge id=":j2_w3" function="walkingarea">
        <lane id=":j2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="3.00" shape="446.80,-10.40 444.80,-10.40 442.80,-8.40 442.80,-6.40 444.02,-6.51 445.02,-6.84 445.80,-7.40 446.36,-8.18 446.69,-9.18"/>
    </edge>
    <edge id=":m_0" function="internal">
        <lane id=":m_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" width="3.20" shape="319.50,4.80 316.50,4.80"/>
        <lane id=":m_0_1" index="1" disallow="pedestrian" speed="13.89" length="3.00" width="3.20" shape="319.50,1.60 316.50,1.60"/>
    </edge>
    <edge id=":m_2" function="internal">
        <lane id=":m_2_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" width="3.20" shape="316.50,-4.80 319.50,-4.80"/>
        <lane id=":m_2_1" index="1" disallow="pedestrian" speed="13.89" length="3.00" width="3.20" shape="316.50,-1.60 319.50,-1.60"/>
    </edge>
    <edge id=":m_c0" function="crossing" crossingEdges="m_j1 j1_m">
        <lane id=":m_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="3.00" shape="318.00,6.40 318.00,-6.40" outlineShape="316.50,6.50 316.50,-6.50 319.50,-7.15 319.50,-8.40 316.50,-8.40 316.50,-6.40 319.50,-6.40 319.50,6.40"/>
    </edge>
    <edge id=":m_w0" function="walkingarea">
        <lane id=":m_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.20" width="3.00" shape="319.50,6.40 316.50,6.40 316.50,8.40 319.50,8.40 319.50,6.40"/>
    </edge>
    <edge id=":m_w1" function="walkingarea">
        <lane id=":m_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.20" width="3.00" shape="319.50,-6.40 319.50,-8.40 316.50,-8.40 316.50,-6.40 319.50,-6.40"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="146.80,150.00 144.80,150.00 155.20,150.00 153.20,150.00"/>
    </edge>
    <edge id=":n2_w0" function="walkingarea">
        <lane id=":n2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="446.80,150.00 444.80,150.00 455.20,150.00 453.20,150.00"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="153.20,-150.00 155.20,-150.00 144.80,-150.00 146.80,-150.00"/>
    </edge>
    <edge id=":s2_w0" function="walkingarea">
        <lane id=":s2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="453.20,-150.00 455.20,-150.00 444.80,-150.00 446.80,-150.00"/>
    </edge>
    <edge id=":w_w0" function="walkingarea">
        <lane id=":w_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-100.00,-6.40 -100.00,-8.40 -100.00,8.40 -100.00,6.40"/>
    </edge>

    <edge id="e_j2" from="e" to="j2" priority="-1">
        <lane id="e_j2_0" index="0" allow="pedestrian" speed="13.89" length="342.80" width="2.00" shape="800.00,7.40 457.20,7.40"/>
        <lane id="e_j2_1" index="1" disallow="pedestrian" speed="13.89" length="342.80" width="3.20" shape="800.00,4.80 457.20,4.80"/>
        <lane id="e_j2_2" index="2" disallow="pedestrian" speed="13.89" length="342.80" width="3.20" shape="800.00,1.60 457.20,1.60"/>
    </edge>
    <edge id="j1_m" from="j1" to="m" priority="-1">
        <lane id="j1_m_0" index="0" allow="pedestrian" speed="13.89" length="159.30" width="2.00" shape="157.20,-7.40 316.50,-7.40"/>
        <lane id="j1_m_1" index="1" disallow="pedestrian" speed="13.89" length="159.30" width="3.20" shape="157.20,-4.80 316.50,-4.80"/>
        <lane id="j1_m_2" index="2" disallow="pedestrian" speed="13.89" length="159.30" width="3.20" shape="157.20,-1.60 316.50,-1.60"/>
    </edge>
    <edge id="j1_n1" from="j1" to="n1" priority="-1">
        <lane id="j1_n1_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="154.20,10.40 154.20,150.00"/>
        <lane id="j1_n1_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="151.60,10.40 151.60,150.00"/>
    </edge>
    <edge id="j1_s1" from="j1" to="s1" priority="-1">
        <lane id="j1_s1_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="145.80,-10.40 145.80,-150.00"/>
        <lane id="j1_s1_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="148.40,-10.40 148.40,-150.00"/>
    </edge>
    <edge id="j1_w" from="j1" to="w" priority="-1">
        <lane id="j1_w_0" index="0" allow="pedestrian" speed="13.89" length="242.80" width="2.00" shape="142.80,7.40 -100.00,7.40"/>
        <lane id="j1_w_1" index="1" disallow="pedestrian" speed="13.89" length="242.80" width="3.20" shape="142.80,4.80 -100.00,4.80"/>
        <lane id="j1_w_2" index="2" disallow="pedestrian" speed="13.89" length="242.80" width="3.20" shape="142.80,1.60 -100.00,1.60"/>
    </edge>
    <edge id="j2_e" from="j2" to="e" priority="-1">
        <lane id="j2_e_0" index="0" allow="pedestrian" speed="13.89" length="342.80" width="2.00" shape="457.20,-7.40 800.00,-7.40"/>
        <lane id="j2_e_1" index="1" disallow="pedestrian" speed="13.89" length="342.80" width="3.20" shape="457.20,-4.80 800.00,-4.80"/>
        <lane id="j2_e_2" index="2" disallow="pedestrian" speed="13.89" length="342.80" width="3.20" shape="457.20,-1.60 800.00,-1.60"/>
    </edge>
    <edge id="j2_m" from="j2" to="m" priority="-1">
        <lane id="j2_m_0" index="0" allow="pedestrian" speed="13.89" length="123.30" width="2.00" shape="442.80,7.40 319.50,7.40"/>
        <lane id="j2_m_1" index="1" disallow="pedestrian" speed="13.89" length="123.30" width="3.20" shape="442.80,4.80 319.50,4.80"/>
        <lane id="j2_m_2" index="2" disallow="pedestrian" speed="13.89" length="123.30" width="3.20" shape="442.80,1.60 319.50,1.60"/>
    </edge>
    <edge id="j2_n2" from="j2" to="n2" priority="-1">
        <lane id="j2_n2_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="454.20,10.40 454.20,150.00"/>
        <lane id="j2_n2_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="451.60,10.40 451.60,150.00"/>
    </edge>
    <edge id="j2_s2" from="j2" to="s2" priority="-1">
        <lane id="j2_s2_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="445.80,-10.40 445.80,-150.00"/>
        <lane id="j2_s2_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="448.40,-10.40 448.40,-150.00"/>
    </edge>
    <edge id="m_j1" from="m" to="j1" priority="-1">
        <lane id="m_j1_0" index="0" allow="pedestrian" speed="13.89" length="159.30" width="2.00" shape="316.50,7.40 157.20,7.40"/>
        <lane id="m_j1_1" index="1" disallow="pedestrian" speed="13.89" length="159.30" width="3.20" shape="316.50,4.80 157.20,4.80"/>
        <lane id="m_j1_2" index="2" disallow="pedestrian" speed="13.89" length="159.30" width="3.20" shape="316.50,1.60 157.20,1.60"/>
    </edge>
    <edge id="m_j2" from="m" to="j2" priority="-1">
        <lane id="m_j2_0" index="0" allow="pedestrian" speed="13.89" length="123.30" width="2.00" shape="319.50,-7.40 442.80,-7.40"/>
        <lane id="m_j2_1" index="1" disallow="pedestrian" speed="13.89" length="123.30" width="3.20" shape="319.50,-4.80 442.80,-4.80"/>
        <lane id="m_j2_2" index="2" disallow="pedestrian" speed="13.89" length="123.30" width="3.20" shape="319.50,-1.60 442.80,-1.60"/>
    </edge>
    <edge id="n1_j1" from="n1" to="j1" priority="-1">
        <lane id="n1_j1_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="145.80,150.00 145.80,10.40"/>
        <lane id="n1_j1_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="148.40,150.00 148.40,10.40"/>
    </edge>
    <edge id="n2_j2" from="n2" to="j2" priority="-1">
        <lane id="n2_j2_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="445.80,150.00 445.80,10.40"/>
        <lane id="n2_j2_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="448.40,150.00 448.40,10.40"/>
    </edge>
    <edge id="s1_j1" from="s1" to="j1" priority="-1">
        <lane id="s1_j1_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="154.20,-150.00 154.20,-10.40"/>
        <lane id="s1_j1_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="151.60,-150.00 151.60,-10.40"/>
    </edge>
    <edge id="s2_j2" from="s2" to="j2" priority="-1">
        <lane id="s2_j2_0" index="0" allow="pedestrian" speed="13.89" length="139.60" width="2.00" shape="454.20,-150.00 454.20,-10.40"/>
        <lane id="s2_j2_1" index="1" disallow="pedestrian" speed="13.89" length="139.60" width="3.20" shape="451.60,-150.00 451.60,-10.40"/>
    </edge>
    <edge id="w_j1" from="w" to="j1" priority="-1">
        <lane id="w_j1_0" index="0" allow="pedestrian" speed="13.89" length="242.80" width="2.00" shape="-100.00,-7.40 142.80,-7.40"/>
        <lane id="w_j1_1" index="1" disallow="pedestrian" speed="13.89" length="242.80" width="3.20" shape="-100.00,-4.80 142.80,-4.80"/>
        <lane id="w_j1_2" index="2" disallow="pedestrian" speed="13.89" length="242.80" width="3.20" shape="-100.00,-1.60 142.80,-1.60"/>
    </edge>

    <junction id="e" type="dead_end" x="800.00" y="0.00" incLanes="j2_e_0 j2_e_1 j2_e_2" intLanes="" shape="800.00,0.00 800.00,-8.40 800.00,0.00"/>
    <junction id="j1" type="priority" x="150.00" y="0.00" incLanes="n1_j1_0 n1_j1_1 m_j1_0 m_j1_1 m_j1_2 s1_j1_0 s1_j1_1 w_j1_0 w_j1_1 w_j1_2 :j1_w2_0 :j1_w0_0" intLanes=":j1_0_0 :j1_1_0 :j1_2_0 :j1_3_0 :j1_4_0 :j1_4_1 :j1_6_0 :j1_7_0 :j1_8_0 :j1_9_0 :j1_10_0 :j1_11_0 :j1_11_1 :j1_13_0 :j1_c0_0 :j1_c1_0" shape="144.80,10.40 155.20,10.40 155.42,9.29 155.70,8.90 156.09,8.62 156.59,8.46 157.20,8.40 157.20,-8.40 156.09,-8.62 155.70,-8.90 155.42,-9.29 155.26,-9.79 155.20,-10.40 144.80,-10.40 144.58,-9.29 144.30,-8.90 143.91,-8.62 143.41,-8.46 142.80,-8.40 142.80,8.40 143.91,8.62 144.30,8.90 144.58,9.29 144.74,9.79">
        <request index="0"  response="1000000000110000" foes="1000000000110000" cont="0"/>
        <request index="1"  response="0011110001110000" foes="0011111001110000" cont="0"/>
        <request index="2"  response="0111100101110000" foes="0111100101110000" cont="0"/>
        <request index="3"  response="0100000000000000" foes="0110000100000000" cont="0"/>
        <request index="4"  response="1100000000000000" foes="1110001100000111" cont="0"/>
        <request index="5"  response="1100000000000000" foes="1110001100000111" cont="0"/>
        <request index="6"  response="0101110000000000" foes="0101111100000110" cont="0"/>
        <request index="7"  response="0101100000000000" foes="0101100000000000" cont="0"/>
        <request index="8"  response="0011100001111000" foes="0011100001111100" cont="0"/>
        <request index="9"  response="1011100001110010" foes="1011100001110010" cont="0"/>
        <request index="10" response="1000000000000000" foes="1000000001000010" cont="0"/>
        <request index="11" response="1100000000000000" foes="1100001111000110" cont="0"/>
        <request index="12" response="1100000000000000" foes="1100001111000110" cont="0"/>
        <request index="13" response="1000000000111000" foes="1000001100111110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0001100011111100" cont="0"/>
        <request index="15" response="0000000000000000" foes="0011111000110001" cont="0"/>
    </junction>
    <junction id="j2" type="priority" x="450.00" y="0.00" incLanes="n2_j2_0 n2_j2_1 e_j2_0 e_j2_1 e_j2_2 s2_j2_0 s2_j2_1 m_j2_0 m_j2_1 m_j2_2 :j2_w1_0 :j2_w3_0" intLanes=":j2_0_0 :j2_1_0 :j2_2_0 :j2_14_0 :j2_4_0 :j2_4_1 :j2_15_0 :j2_7_0 :j2_8_0 :j2_9_0 :j2_16_0 :j2_11_0 :j2_11_1 :j2_17_0 :j2_c0_0 :j2_c1_0" shape="444.80,10.40 455.20,10.40 455.42,9.29 455.70,8.90 456.09,8.62 456.59,8.46 457.20,8.40 457.20,-8.40 456.09,-8.62 455.70,-8.90 455.42,-9.29 455.26,-9.79 455.20,-10.40 444.80,-10.40 444.58,-9.29 444.30,-8.90 443.91,-8.62 443.41,-8.46 442.80,-8.40 442.80,8.40 443.91,8.62 444.30,8.90 444.58,9.29 444.74,9.79">
        <request index="0"  response="0100000000110000" foes="0100000000110000" cont="0"/>
        <request index="1"  response="1111110001110000" foes="1111111001110000" cont="0"/>
        <request index="2"  response="0111100101110000" foes="0111100101110000" cont="0"/>
        <request index="3"  response="0100000000000000" foes="0110000100000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0010001100000111" cont="0"/>
        <request index="5"  response="0000000000000000" foes="0010001100000111" cont="0"/>
        <request index="6"  response="1001110000000000" foes="1001111100000110" cont="1"/>
        <request index="7"  response="1001100000000000" foes="1001100000000000" cont="0"/>
        <request index="8"  response="1111100001111000" foes="1111100001111100" cont="0"/>
        <request index="9"  response="1011100001110010" foes="1011100001110010" cont="0"/>
        <request index="10" response="1000000000000000" foes="1000000001000010" cont="1"/>
        <request index="11" response="0000000000000000" foes="0000001111000110" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000001111000110" cont="0"/>
        <request index="13" response="0100000000111000" foes="0100001100111110" cont="1"/>
        <request index="14" response="0000000000000000" foes="0010000100001111" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000011111000010" cont="0"/>
    </junction>
    <junction id="m" type="priority" x="318.00" y="0.00" incLanes="j2_m_0 j2_m_1 j2_m_2 j1_m_0 j1_m_1 j1_m_2 :m_w0_0" intLanes=":m_0_0 :m_0_1 :m_2_0 :m_2_1 :m_c0_0" shape="319.50,8.40 319.50,-8.40 316.50,-8.40 316.50,8.40">
        <request index="0" response="10000" foes="10000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00000" foes="01111" cont="0"/>
    </junction>
    <junction id="n1" type="dead_end" x="150.00" y="150.00" incLanes="j1_n1_0 j1_n1_1" intLanes="" shape="150.00,150.00 155.20,150.00 150.00,150.00"/>
    <junction id="n2" type="dead_end" x="450.00" y="150.00" incLanes="j2_n2_0 j2_n2_1" intLanes="" shape="450.00,150.00 455.20,150.00 450.00,150.00"/>
    <junction id="s1" type="dead_end" x="150.00" y="-150.00" incLanes="j1_s1_0 j1_s1_1" intLanes="" shape="150.00,-150.00 144.80,-150.00 150.00,-150.00"/>
    <junction id="s2" type="dead_end" x="450.00" y="-150.00" incLanes="j2_s2_0 j2_s2_1" intLanes="" shape="450.00,-150.00 444.80,-150.00 450.00,-150.00"/>
    <junction id="w" type="dead_end" x="-100.00" y="0.00" incLanes="j1_w_0 j1_w_1 j1_w_2" intLanes="" shape="-100.00,0.00 -100.00,8.40 -100.00,0.00"/>

    <junction id=":j2_14_0" type="internal" x="452.28" y="7.40" incLanes=":j2_3_0" intLanes=":j2_8_0 :j2_13_0 :j2_c0_0"/>
    <junction id=":j2_15_0" type="internal" x="453.56" y="0.89" incLanes=":j2_6_0 m_j2_1 m_j2_2" intLanes=":j2_1_0 :j2_2_0 :j2_8_0 :j2_9_0 :j2_10_0 :j2_11_0 :j2_11_1 :j2_c1_0"/>
    <junction id=":j2_16_0" type="internal" x="447.72" y="-7.40" incLanes=":j2_10_0" intLanes=":j2_1_0 :j2_6_0 :j2_c1_0"/>
    <junction id=":j2_17_0" type="internal" x="446.44" y="-0.89" incLanes=":j2_13_0 e_j2_1 e_j2_2" intLanes=":j2_1_0 :j2_2_0 :j2_3_0 :j2_4_0 :j2_4_1 :j2_8_0 :j2_9_0 :j2_c0_0"/>

    <connection from="e_j2" to="j2_n2" fromLane="1" toLane="1" via=":j2_3_0" dir="r" state="m"/>
    <connection from="e_j2" to="j2_m" fromLane="1" toLane="1" via=":j2_4_0" dir="s" state="M"/>
    <connection from="e_j2" to="j2_m" fromLane="2" toLane="2" via=":j2_4_1" dir="s" state="M"/>
    <connection from="e_j2" to="j2_s2" fromLane="2" toLane="1" via=":j2_6_0" dir="l" state="m"/>
    <connection from="j1_m" to="m_j2" fromLane="1" toLane="1" via=":m_2_0" dir="s" state="m"/>
    <connection from="j1_m" to="m_j2" fromLane="2" toLane="2" via=":m_2_1" dir="s" state="m"/>
    <connection from="j2_m" to="m_j1" fromLane="1" toLane="1" via=":m_0_0" dir="s" state="m"/>
    <connection from="j2_m" to="m_j1" fromLane="2" toLane="2" via=":m_0_1" dir="s" state="m"/>
    <connection from="m_j1" to="j1_n1" fromLane="1" toLane="1" via=":j1_3_0" dir="r" state="m"/>
    <connection from="m_j1" to="j1_w" fromLane="1" toLane="1" via=":j1_4_0" dir="s" state="m"/>
    <connection from="m_j1" to="j1_w" fromLane="2" toLane="2" via=":j1_4_1" dir="s" state="m"/>
    <connection from="m_j1" to="j1_s1" fromLane="2" toLane="1" via=":j1_6_0" dir="l" state="m"/>
    <connection from="m_j2" to="j2_s2" fromLane="1" toLane="1" via=":j2_10_0" dir="r" state="m"/>
    <connection from="m_j2" to="j2_e" fromLane="1" toLane="1" via=":j2_11_0" dir="s" state="M"/>
    <connection from="m_j2" to="j2_e" fromLane="2" toLane="2" via=":j2_11_1" dir="s" state="M"/>
    <connection from="m_j2" to="j2_n2" fromLane="2" toLane="1" via=":j2_13_0" dir="l" state="m"/>
    <connection from="n1_j1" to="j1_w" fromLane="1" toLane="1" via=":j1_0_0" dir="r" state="m"/>
    <connection from="n1_j1" to="j1_s1" fromLane="1" toLane="1" via=":j1_1_0" dir="s" state="m"/>
    <connection from="n1_j1" to="j1_m" fromLane="1" toLane="2" via=":j1_2_0" dir="l" state="m"/>
    <connection from="n2_j2" to="j2_m" fromLane="1" toLane="1" via=":j2_0_0" dir="r" state="m"/>
    <connection from="n2_j2" to="j2_s2" fromLane="1" toLane="1" via=":j2_1_0" dir="s" state="m"/>
    <connection from="n2_j2" to="j2_e" fromLane="1" toLane="2" via=":j2_2_0" dir="l" state="m"/>
    <connection from="s1_j1" to="j1_m" fromLane="1" toLane="1" via=":j1_7_0" dir="r" state="m"/>
    <connection from="s1_j1" to="j1_n1" fromLane="1" toLane="1" via=":j1_8_0" dir="s" state="m"/>
    <connection from="s1_j1" to="j1_w" fromLane="1" toLane="2" via=":j1_9_0" dir="l" state="m"/>
    <connection from="s2_j2" to="j2_e" fromLane="1" toLane="1" via=":j2_7_0" dir="r" state="m"/>
    <connection from="s2_j2" to="j2_n2" fromLane="1" toLane="1" via=":j2_8_0" dir="s" state="m"/>
    <connection from="s2_j2" to="j2_m" fromLane="1" toLane="2" via=":j2_9_0" dir="l" state="m"/>
    <connection from="w_j1" to="j1_s1" fromLane="1" toLane="1" via=":j1_10_0" dir="r" state="m"/>
    <connection from="w_j1" to="j1_m" fromLane="1" toLane="1" via=":j1_11_0" dir="s" state="m"/>
    <connection from="w_j1" to="j1_m" fromLane="2" toLane="2" via=":j1_11_1" dir="s" state="m"/>
    <connection from="w_j1" to="j1_n1" fromLane="2" toLane="1" via=":j1_13_0" dir="l" state="m"/>

    <connection from=":j1_0" to="j1_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j1_1" to="j1_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j1_2" to="j1_m" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":j1_3" to="j1_n1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j1_4" to="j1_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j1_4" to="j1_w" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j1_6" to="j1_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j1_7" to="j1_m" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j1_8" to="j1_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j1_9" to="j1_w" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":j1_10" to="j1_s1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j1_11" to="j1_m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j1_11" to="j1_m" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j1_13" to="j1_n1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j2_0" to="j2_m" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j2_1" to="j2_s2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j2_2" to="j2_e" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":j2_3" to="j2_n2" fromLane="0" toLane="1" via=":j2_14_0" dir="r" state="m"/>
    <connection from=":j2_14" to="j2_n2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j2_4" to="j2_m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j2_4" to="j2_m" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j2_6" to="j2_s2" fromLane="0" toLane="1" via=":j2_15_0" dir="l" state="m"/>
    <connection from=":j2_15" to="j2_s2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j2_7" to="j2_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j2_8" to="j2_n2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j2_9" to="j2_m" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":j2_10" to="j2_s2" fromLane="0" toLane="1" via=":j2_16_0" dir="r" state="m"/>
    <connection from=":j2_16" to="j2_s2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j2_11" to="j2_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j2_11" to="j2_e" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j2_13" to="j2_n2" fromLane="0" toLane="1" via=":j2_17_0" dir="l" state="m"/>
    <connection from=":j2_17" to="j2_n2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_0" to="m_j1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_0" to="m_j1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m_2" to="m_j2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_2" to="m_j2" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":e_w0" to="e_j2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j2_e" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_c0" to=":j1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_c1" to=":j1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_w0" to=":j1_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_w0" to="j1_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_j1" to=":j1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_w1" to="j1_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_j1" to=":j1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_w2" to=":j1_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_w2" to="j1_m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_j1" to=":j1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j1_w3" to="j1_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_j1" to=":j1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_c0" to=":j2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_c1" to=":j2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_w0" to="j2_m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n2_j2" to=":j2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_w1" to=":j2_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_w1" to="j2_n2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_j2" to=":j2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_w2" to="j2_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2_j2" to=":j2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_w3" to=":j2_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j2_w3" to="j2_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_j2" to=":j2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_c0" to=":m_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w0" to=":m_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w0" to="m_j1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j2_m" to=":m_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w1" to="m_j2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j1_m" to=":m_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to="n1_j1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j1_n1" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w0" to="n2_j2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j2_n2" to=":n2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w0" to="s1_j1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j1_s1" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w0" to="s2_j2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j2_s2" to=":s2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w0" to="w_j1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j1_w" to=":w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
