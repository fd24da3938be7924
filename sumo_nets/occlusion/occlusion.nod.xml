<?xml version="1.0" encoding="UTF-8"?>
<!-- Scenario 1: a straight two-way street; the crossing at x = 39 m is where a pedestrian may step out. -->
<nodes>
    <node id="w" x="-100.0" y="0.0" type="priority"/>
    <node id="c" x="39.0" y="0.0" type="priority"/>
    <node id="e" x="400.0" y="0.0" type="priority"/>
</nodes>
