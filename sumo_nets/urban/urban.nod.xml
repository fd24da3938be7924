<?xml version="1.0" encoding="UTF-8"?>
<!-- An urban street, 900 m west to east, with two junctions (side streets north and south) and a
     mid-block crossing at x = 318 m just past a bus stop. -->
<nodes>
    <node id="w" x="-100.0" y="0.0" type="priority"/>
    <node id="j1" x="150.0" y="0.0" type="priority"/>
    <node id="m" x="318.0" y="0.0" type="priority"/>
    <node id="j2" x="450.0" y="0.0" type="priority"/>
    <node id="e" x="800.0" y="0.0" type="priority"/>
    <node id="n1" x="150.0" y="150.0" type="priority"/>
    <node id="s1" x="150.0" y="-150.0" type="priority"/>
    <node id="n2" x="450.0" y="150.0" type="priority"/>
    <node id="s2" x="450.0" y="-150.0" type="priority"/>
</nodes>
