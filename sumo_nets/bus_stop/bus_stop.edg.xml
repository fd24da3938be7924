<?xml version="1.0" encoding="UTF-8"?>
<!-- Every street: a 2 m sidewalk (lane 0) and one 3.2 m lane per direction (cars, bicycles and
     buses); the first piece of the north arm out of the junction (n_out1) has a bus bay (lane 1,
     buses only) where the bus stop is, beside the general lane (lane 2). -->
<edges>
    <edge id="w_in0" from="w0" to="w1" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="w_in1" from="w1" to="J" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="w_out1" from="J" to="w1" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="w_out0" from="w1" to="w0" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="e_in" from="e" to="J" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="e_out" from="J" to="e" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="s_in" from="s" to="J" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="s_out" from="J" to="s" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="n_out1" from="J" to="n1" priority="1" numLanes="3" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="bus" width="3.2"/>
        <lane index="2" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="n_out2" from="n1" to="n2" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="n_in2" from="n2" to="n1" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
    <edge id="n_in1" from="n1" to="J" priority="1" numLanes="2" speed="13.89">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" disallow="pedestrian" width="3.2"/>
    </edge>
</edges>
