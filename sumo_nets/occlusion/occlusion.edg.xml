<?xml version="1.0" encoding="UTF-8"?>
<!-- Eastbound: sidewalk (0), kerbside parking lane (1, 2.5 m), driving lane (2, 3 m).
     Westbound: driving lane (0, 3 m), sidewalk (1).  Lanes spread to the right of the edge line, so
     the eastbound driving lane's centre is at y = -1.5 m: road frame y = SUMO y + 1.5. -->
<edges>
    <edge id="wc" from="w" to="c" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="2.5"/>
        <lane index="2" disallow="pedestrian" width="3.0"/>
    </edge>
    <edge id="ce" from="c" to="e" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="2.5"/>
        <lane index="2" disallow="pedestrian" width="3.0"/>
    </edge>
    <edge id="ec" from="e" to="c" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.0"/>
    </edge>
    <edge id="cw" from="c" to="w" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.0"/>
    </edge>
</edges>
