<?xml version="1.0" encoding="UTF-8"?>
<!-- A hand-written cross junction with traffic lights (J) and a bus stop on its north arm: streets
     of 100 to 150 m, the west and north arms in two pieces (the ego's route: in from the west in
     two edges, left at the lights, past the bus stop, out to the north in two edges). -->
<nodes>
    <node id="w0" x="-200.0" y="0.0" type="priority"/>
    <node id="w1" x="-100.0" y="0.0" type="priority"/>
    <node id="J" x="0.0" y="0.0" type="traffic_light"/>
    <node id="e" x="150.0" y="0.0" type="priority"/>
    <node id="s" x="0.0" y="-150.0" type="priority"/>
    <node id="n1" x="0.0" y="100.0" type="priority"/>
    <node id="n2" x="0.0" y="200.0" type="priority"/>
</nodes>
