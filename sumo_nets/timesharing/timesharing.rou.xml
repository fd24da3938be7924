<?xml version="1.0" encoding="UTF-8"?>
<!-- Scenario 2 on SUMO: the adapter adds the ego (a kinematic bicycle driven by moveToXY). -->
<routes>
    <vType id="ego" vClass="passenger" length="5.0" width="2.0" minGap="0.0" guiShape="passenger"/>
    <vType id="parked" vClass="passenger" length="5.0" width="2.0" minGap="0.0"/>
    <route id="east" edges="we"/>
</routes>
