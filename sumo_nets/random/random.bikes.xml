<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 12:57:33.803129 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="random.net.xml"/>
    <output-trip-file value="random.bikes.xml"/>
    <route-file value="random.bikes.rou.xml"/>
    <prefix value="bike"/>
    <vehicle-class value="bicycle"/>
    <fringe-factor value="10"/>
    <seed value="8"/>
    <min-distance value="150.0"/>
    <end value="900.0"/>
    <period value="30.0"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vType id="bike_bicycle" vClass="bicycle"/>
    <trip id="bike0" depart="0.00" from="-286" to="96" type="bike_bicycle"/>
    <trip id="bike1" depart="30.00" from="-276" to="444" type="bike_bicycle"/>
    <trip id="bike2" depart="60.00" from="-215" to="276" type="bike_bicycle"/>
    <trip id="bike3" depart="90.00" from="-444" to="3" type="bike_bicycle"/>
    <trip id="bike4" depart="120.00" from="-286" to="5" type="bike_bicycle"/>
    <trip id="bike5" depart="150.00" from="-215" to="276" type="bike_bicycle"/>
    <trip id="bike6" depart="180.00" from="-204" to="286" type="bike_bicycle"/>
    <trip id="bike7" depart="210.00" from="-404" to="571" type="bike_bicycle"/>
    <trip id="bike8" depart="240.00" from="-3" to="204" type="bike_bicycle"/>
    <trip id="bike9" depart="270.00" from="-294" to="96" type="bike_bicycle"/>
    <trip id="bike10" depart="300.00" from="-204" to="440" type="bike_bicycle"/>
    <trip id="bike11" depart="330.00" from="-3" to="444" type="bike_bicycle"/>
    <trip id="bike12" depart="360.00" from="-3" to="444" type="bike_bicycle"/>
    <trip id="bike13" depart="390.00" from="-410" to="440" type="bike_bicycle"/>
    <trip id="bike14" depart="420.00" from="-96" to="410" type="bike_bicycle"/>
    <trip id="bike15" depart="450.00" from="-276" to="-71" type="bike_bicycle"/>
    <trip id="bike16" depart="480.00" from="215" to="404" type="bike_bicycle"/>
    <trip id="bike17" depart="510.00" from="-286" to="96" type="bike_bicycle"/>
    <trip id="bike18" depart="540.00" from="-96" to="286" type="bike_bicycle"/>
    <trip id="bike19" depart="570.00" from="-3" to="571" type="bike_bicycle"/>
    <trip id="bike20" depart="600.00" from="-238" to="444" type="bike_bicycle"/>
    <trip id="bike21" depart="630.00" from="-464" to="96" type="bike_bicycle"/>
    <trip id="bike22" depart="660.00" from="-71" to="404" type="bike_bicycle"/>
    <trip id="bike23" depart="690.00" from="-286" to="204" type="bike_bicycle"/>
    <trip id="bike24" depart="720.00" from="-204" to="571" type="bike_bicycle"/>
    <trip id="bike25" depart="750.00" from="-410" to="444" type="bike_bicycle"/>
    <trip id="bike26" depart="780.00" from="-17" to="294" type="bike_bicycle"/>
    <trip id="bike27" depart="810.00" from="-294" to="3" type="bike_bicycle"/>
    <trip id="bike28" depart="840.00" from="-404" to="215" type="bike_bicycle"/>
    <trip id="bike29" depart="870.00" from="-464" to="96" type="bike_bicycle"/>
</routes>
