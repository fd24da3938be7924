<?xml version="1.0" encoding="UTF-8"?>
<!-- Types and routes for Scenario 1 on SUMO.  The adapter adds the ego (driven by moveToXY), one
     parked vehicle per occluder of the scenario and, when the ego comes near a site with a present
     pedestrian, a person who steps out on the crossing.  The bus below parks at the kerb like the
     paper's (x 24-36 m) so that the config also shows the scene on its own (sumo-gui). -->
<routes>
    <vType id="ego" vClass="passenger" length="5.0" width="2.0" minGap="0.0" guiShape="passenger"/>
    <vType id="parked" vClass="bus" length="12.0" width="2.5" minGap="0.0" guiShape="bus"/>
    <vType id="walker" vClass="pedestrian" speed="1.4" width="0.6" length="0.6"/>
    <route id="east" edges="wc ce"/>
    <vehicle id="bus" type="parked" route="east" depart="0" departLane="1" departPos="136.0" departSpeed="0">
        <stop lane="wc_1" startPos="123.5" endPos="136.0" parking="true" duration="100000"/>
    </vehicle>
</routes>
