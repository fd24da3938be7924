<?xml version="1.0" encoding="UTF-8"?>
<!-- Buildings of the grid (SUMO polygons of type "building", in the net's frame, as polyconvert
     writes them): two blocks on the western corners of the junction B0 (160, 60), 2 m back from
     the sidewalks.  Driving east towards B0, the ego cannot see past them up the northern street
     (B1B0) or down the southern one (bottom1B0) until it is close to the junction. -->
<additional>
    <poly id="block_B0_nw" type="building" color="0.6,0.5,0.4" fill="true" layer="1"
          shape="110.0,67.2 152.8,67.2 152.8,140.0 110.0,140.0"/>
    <poly id="block_B0_sw" type="building" color="0.6,0.5,0.4" fill="true" layer="1"
          shape="110.0,10.0 152.8,10.0 152.8,52.8 110.0,52.8"/>
</additional>
