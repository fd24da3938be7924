<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-14T03:03:44.468516+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="timesharing.nod.xml"/>
        <edge-files value="timesharing.edg.xml"/>
    </input>

    <output>
        <output-file value="timesharing.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-50.00,0.00,1000.00,0.00" origBoundary="-50.00,0.00,1000.00,0.00" projParameter="!"/>

    <edge id="we" from="w" to="e" priority="-1">
        <lane id="we_0" index="0" speed="13.89" length="1050.00" width="3.00" shape="-50.00,-1.50 1000.00,-1.50"/>
    </edge>

    <junction id="e" type="dead_end" x="1000.00" y="0.00" incLanes="we_0" intLanes="" shape="1000.00,-3.00 1000.00,0.00"/>
    <junction id="w" type="dead_end" x="-50.00" y="0.00" incLanes="" intLanes="" shape="-50.00,0.00 -50.00,-3.00"/>

</net>
