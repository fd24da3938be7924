<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T02:43:09.732955+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="occlusion.nod.xml"/>
        <edge-files value="occlusion.edg.xml"/>
        <connection-files value="occlusion.con.xml"/>
    </input>

    <output>
        <output-file value="occlusion.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <verbose value="false"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-100.00,0.00,400.00,0.00" origBoundary="-100.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" width="3.00" shape="40.50,1.50 37.50,1.50"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" width="2.50" shape="37.50,-4.25 40.50,-4.25"/>
        <lane id=":c_1_1" index="1" disallow="pedestrian" speed="13.89" length="3.00" width="3.00" shape="37.50,-1.50 40.50,-1.50"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="cw wc">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="8.50" width="3.00" shape="39.00,3.00 39.00,-5.50" outlineShape="37.50,3.00 37.50,-5.60 40.50,-6.25 40.50,-7.50 37.50,-7.50 37.50,-5.50 40.50,-5.50 40.50,3.00"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.20" width="3.00" shape="40.50,3.00 37.50,3.00 37.50,5.00 40.50,5.00 40.50,3.00"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.20" width="3.00" shape="40.50,-5.50 40.50,-7.50 37.50,-7.50 37.50,-5.50 40.50,-5.50"/>
    </edge>
    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.50" width="2.00" shape="400.00,3.00 400.00,5.00 400.00,-7.50 400.00,-5.50"/>
    </edge>
    <edge id=":w_w0" function="walkingarea">
        <lane id=":w_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.50" width="2.00" shape="-100.00,-5.50 -100.00,-7.50 -100.00,5.00 -100.00,3.00"/>
    </edge>

    <edge id="ce" from="c" to="e" priority="-1">
        <lane id="ce_0" index="0" allow="pedestrian" speed="13.89" length="359.50" width="2.00" shape="40.50,-6.50 400.00,-6.50"/>
        <lane id="ce_1" index="1" disallow="pedestrian" speed="13.89" length="359.50" width="2.50" shape="40.50,-4.25 400.00,-4.25"/>
        <lane id="ce_2" index="2" disallow="pedestrian" speed="13.89" length="359.50" width="3.00" shape="40.50,-1.50 400.00,-1.50"/>
    </edge>
    <edge id="cw" from="c" to="w" priority="-1">
        <lane id="cw_0" index="0" allow="pedestrian" speed="13.89" length="137.50" width="2.00" shape="37.50,4.00 -100.00,4.00"/>
        <lane id="cw_1" index="1" disallow="pedestrian" speed="13.89" length="137.50" width="3.00" shape="37.50,1.50 -100.00,1.50"/>
    </edge>
    <edge id="ec" from="e" to="c" priority="-1">
        <lane id="ec_0" index="0" allow="pedestrian" speed="13.89" length="359.50" width="2.00" shape="400.00,4.00 40.50,4.00"/>
        <lane id="ec_1" index="1" disallow="pedestrian" speed="13.89" length="359.50" width="3.00" shape="400.00,1.50 40.50,1.50"/>
    </edge>
    <edge id="wc" from="w" to="c" priority="-1">
        <lane id="wc_0" index="0" allow="pedestrian" speed="13.89" length="137.50" width="2.00" shape="-100.00,-6.50 37.50,-6.50"/>
        <lane id="wc_1" index="1" disallow="pedestrian" speed="13.89" length="137.50" width="2.50" shape="-100.00,-4.25 37.50,-4.25"/>
        <lane id="wc_2" index="2" disallow="pedestrian" speed="13.89" length="137.50" width="3.00" shape="-100.00,-1.50 37.50,-1.50"/>
    </edge>

    <junction id="c" type="priority" x="39.00" y="0.00" incLanes="ec_0 ec_1 wc_0 wc_1 wc_2 :c_w0_0" intLanes=":c_0_0 :c_1_0 :c_1_1 :c_c0_0" shape="40.50,5.00 40.50,-7.50 37.50,-7.50 37.50,5.00">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="1000" foes="1000" cont="0"/>
        <request index="3" response="0000" foes="0111" cont="0"/>
    </junction>
    <junction id="e" type="dead_end" x="400.00" y="0.00" incLanes="ce_0 ce_1 ce_2" intLanes="" shape="400.00,0.00 400.00,-7.50 400.00,0.00"/>
    <junction id="w" type="dead_end" x="-100.00" y="0.00" incLanes="cw_0 cw_1" intLanes="" shape="-100.00,0.00 -100.00,5.00 -100.00,0.00"/>

    <connection from="ec" to="cw" fromLane="1" toLane="1" via=":c_0_0" dir="s" state="m"/>
    <connection from="wc" to="ce" fromLane="1" toLane="1" via=":c_1_0" dir="s" state="m"/>
    <connection from="wc" to="ce" fromLane="2" toLane="2" via=":c_1_1" dir="s" state="m"/>

    <connection from=":c_0" to="cw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_1" to="ce" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_1" to="ce" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":c_c0" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w0" to=":c_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w0" to="cw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ec" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w1" to="ce" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wc" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w0" to="ec" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ce" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w0" to="wc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cw" to=":w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
