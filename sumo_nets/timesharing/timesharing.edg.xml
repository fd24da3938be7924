<?xml version="1.0" encoding="UTF-8"?>
<!-- One lane spread to the right of the edge line: its centre is at y = -3.0/2, so road y = SUMO y + 3.0/2. -->
<edges>
    <edge id="we" from="w" to="e" numLanes="1" speed="13.89" spreadType="right" width="3.0"/>
</edges>
