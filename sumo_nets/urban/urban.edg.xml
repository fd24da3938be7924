<?xml version="1.0" encoding="UTF-8"?>
<!-- Main street: per direction a sidewalk (lane 0) and two 3.2 m lanes; eastbound the bus stops in
     lane 1 and the ego drives in lane 2 (centre at y = -4.8 m: road y = SUMO y + 4.8).  Side streets:
     one lane and a sidewalk per direction. -->
<edges>
    <edge id="w_j1" from="w" to="j1" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j1_w" from="j1" to="w" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j1_m" from="j1" to="m" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="m_j1" from="m" to="j1" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="m_j2" from="m" to="j2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j2_m" from="j2" to="m" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j2_e" from="j2" to="e" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="e_j2" from="e" to="j2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="n1_j1" from="n1" to="j1" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j1_s1" from="j1" to="s1" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="s1_j1" from="s1" to="j1" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j1_n1" from="j1" to="n1" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="n2_j2" from="n2" to="j2" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j2_s2" from="j2" to="s2" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="s2_j2" from="s2" to="j2" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="j2_n2" from="j2" to="n2" numLanes="2" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
</edges>
