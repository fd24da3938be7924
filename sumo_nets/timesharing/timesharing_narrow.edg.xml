<?xml version="1.0" encoding="UTF-8"?>
<!-- One lane spread to the right of the edge line: its centre is at y = -2.5/2, so road y = SUMO y + 2.5/2. -->
<edges>
    <edge id="we" from="w" to="e" numLanes="1" speed="13.89" spreadType="right" width="2.5"/>
</edges>
