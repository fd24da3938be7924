<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <connection from="wc" to="ce" fromLane="1" toLane="1"/>
    <connection from="wc" to="ce" fromLane="2" toLane="2"/>
    <connection from="ec" to="cw" fromLane="1" toLane="1"/>
    <!-- persons have priority on the crossing: they step out without waiting for a gap -->
    <crossing node="c" edges="wc cw" priority="1" width="3.0"/>
</connections>
