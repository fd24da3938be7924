<?xml version="1.0" encoding="UTF-8"?>
<!-- The junction's connections for the three arms that lead into the north arm (netconvert guesses
     none of an edge's connections once some are given): buses from the south go straight into
     the bus bay (lane 1 of n_out1) and leave it merging into the north arm's lane; cars turning in
     from the west and the east, and going straight from the south, use the general lane (lane 2). -->
<connections>
    <connection from="s_in" to="n_out1" fromLane="1" toLane="1"/>
    <connection from="s_in" to="n_out1" fromLane="1" toLane="2"/>
    <connection from="s_in" to="w_out1" fromLane="1" toLane="1"/>
    <connection from="s_in" to="e_out" fromLane="1" toLane="1"/>
    <connection from="w_in1" to="n_out1" fromLane="1" toLane="2"/>
    <connection from="w_in1" to="e_out" fromLane="1" toLane="1"/>
    <connection from="w_in1" to="s_out" fromLane="1" toLane="1"/>
    <connection from="e_in" to="n_out1" fromLane="1" toLane="2"/>
    <connection from="e_in" to="w_out1" fromLane="1" toLane="1"/>
    <connection from="e_in" to="s_out" fromLane="1" toLane="1"/>
    <connection from="n_out1" to="n_out2" fromLane="1" toLane="1"/>
    <connection from="n_out1" to="n_out2" fromLane="2" toLane="1"/>
</connections>
