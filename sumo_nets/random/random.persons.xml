<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17 12:57:35.052449 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="random.net.xml"/>
    <output-trip-file value="random.persons.xml"/>
    <route-file value="random.persons.rou.xml"/>
    <persons value="True"/>
    <prefix value="ped"/>
    <seed value="9"/>
    <max-distance value="400.0"/>
    <end value="900.0"/>
    <period value="8.0"/>
</configuration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <person id="ped0" depart="0.00">
        <walk from="-238" to="464"/>
    </person>
    <person id="ped1" depart="8.00">
        <walk from="-114" to="114"/>
    </person>
    <person id="ped2" depart="16.00">
        <walk from="5" to="-215"/>
    </person>
    <person id="ped3" depart="24.00">
        <walk from="204" to="226"/>
    </person>
    <person id="ped4" depart="32.00">
        <walk from="286" to="-88"/>
    </person>
    <person id="ped5" depart="40.00">
        <walk from="288" to="-244"/>
    </person>
    <person id="ped6" depart="48.00">
        <walk from="-288" to="-226"/>
    </person>
    <person id="ped7" depart="56.00">
        <walk from="114" to="71"/>
    </person>
    <person id="ped8" depart="64.00">
        <walk from="215" to="3"/>
    </person>
    <person id="ped9" depart="72.00">
        <walk from="-226" to="-404"/>
    </person>
    <person id="ped10" depart="80.00">
        <walk from="254" to="288"/>
    </person>
    <person id="ped11" depart="88.00">
        <walk from="-71" to="-215"/>
    </person>
    <person id="ped12" depart="96.00">
        <walk from="-404" to="410"/>
    </person>
    <person id="ped13" depart="104.00">
        <walk from="-276" to="5"/>
    </person>
    <person id="ped14" depart="112.00">
        <walk from="-464" to="-96"/>
    </person>
    <person id="ped15" depart="120.00">
        <walk from="-17" to="-71"/>
    </person>
    <person id="ped16" depart="128.00">
        <walk from="571" to="-226"/>
    </person>
    <person id="ped17" depart="136.00">
        <walk from="215" to="-238"/>
    </person>
    <person id="ped18" depart="144.00">
        <walk from="211" to="5"/>
    </person>
    <person id="ped19" depart="152.00">
        <walk from="-286" to="-114"/>
    </person>
    <person id="ped20" depart="160.00">
        <walk from="-215" to="17"/>
    </person>
    <person id="ped21" depart="168.00">
        <walk from="-114" to="-215"/>
    </person>
    <person id="ped22" depart="176.00">
        <walk from="-96" to="71"/>
    </person>
    <person id="ped23" depart="184.00">
        <walk from="-71" to="-5"/>
    </person>
    <person id="ped24" depart="192.00">
        <walk from="238" to="-215"/>
    </person>
    <person id="ped25" depart="200.00">
        <walk from="211" to="-254"/>
    </person>
    <person id="ped26" depart="208.00">
        <walk from="226" to="88"/>
    </person>
    <person id="ped27" depart="216.00">
        <walk from="-204" to="204"/>
    </person>
    <person id="ped28" depart="224.00">
        <walk from="226" to="-244"/>
    </person>
    <person id="ped29" depart="232.00">
        <walk from="-3" to="96"/>
    </person>
    <person id="ped30" depart="240.00">
        <walk from="96" to="-238"/>
    </person>
    <person id="ped31" depart="248.00">
        <walk from="286" to="88"/>
    </person>
    <person id="ped32" depart="256.00">
        <walk from="-288" to="226"/>
    </person>
    <person id="ped33" depart="264.00">
        <walk from="254" to="215"/>
    </person>
    <person id="ped34" depart="272.00">
        <walk from="3" to="-215"/>
    </person>
    <person id="ped35" depart="280.00">
        <walk from="-444" to="464"/>
    </person>
    <person id="ped36" depart="288.00">
        <walk from="215" to="-88"/>
    </person>
    <person id="ped37" depart="296.00">
        <walk from="-571" to="96"/>
    </person>
    <person id="ped38" depart="304.00">
        <walk from="211" to="-114"/>
    </person>
    <person id="ped39" depart="312.00">
        <walk from="404" to="-440"/>
    </person>
    <person id="ped40" depart="320.00">
        <walk from="-71" to="-286"/>
    </person>
    <person id="ped41" depart="328.00">
        <walk from="-88" to="-440"/>
    </person>
    <person id="ped42" depart="336.00">
        <walk from="-215" to="238"/>
    </person>
    <person id="ped43" depart="344.00">
        <walk from="-226" to="404"/>
    </person>
    <person id="ped44" depart="352.00">
        <walk from="-17" to="404"/>
    </person>
    <person id="ped45" depart="360.00">
        <walk from="410" to="-96"/>
    </person>
    <person id="ped46" depart="368.00">
        <walk from="286" to="-294"/>
    </person>
    <person id="ped47" depart="376.00">
        <walk from="288" to="-71"/>
    </person>
    <person id="ped48" depart="384.00">
        <walk from="-288" to="94"/>
    </person>
    <person id="ped49" depart="392.00">
        <walk from="444" to="-464"/>
    </person>
    <person id="ped50" depart="400.00">
        <walk from="254" to="-254"/>
    </person>
    <person id="ped51" depart="408.00">
        <walk from="444" to="-294"/>
    </person>
    <person id="ped52" depart="416.00">
        <walk from="-204" to="94"/>
    </person>
    <person id="ped53" depart="424.00">
        <walk from="-254" to="88"/>
    </person>
    <person id="ped54" depart="432.00">
        <walk from="96" to="226"/>
    </person>
    <person id="ped55" depart="440.00">
        <walk from="-114" to="-211"/>
    </person>
    <person id="ped56" depart="448.00">
        <walk from="226" to="94"/>
    </person>
    <person id="ped57" depart="456.00">
        <walk from="-444" to="-244"/>
    </person>
    <person id="ped58" depart="464.00">
        <walk from="211" to="-238"/>
    </person>
    <person id="ped59" depart="472.00">
        <walk from="-215" to="204"/>
    </person>
    <person id="ped60" depart="480.00">
        <walk from="276" to="-211"/>
    </person>
    <person id="ped61" depart="488.00">
        <walk from="-88" to="286"/>
    </person>
    <person id="ped62" depart="496.00">
        <walk from="3" to="-5"/>
    </person>
    <person id="ped63" depart="504.00">
        <walk from="5" to="-254"/>
    </person>
    <person id="ped64" depart="512.00">
        <walk from="286" to="3"/>
    </person>
    <person id="ped65" depart="520.00">
        <walk from="5" to="-96"/>
    </person>
    <person id="ped66" depart="528.00">
        <walk from="-215" to="-204"/>
    </person>
    <person id="ped67" depart="536.00">
        <walk from="17" to="-254"/>
    </person>
    <person id="ped68" depart="544.00">
        <walk from="238" to="-215"/>
    </person>
    <person id="ped69" depart="552.00">
        <walk from="404" to="-288"/>
    </person>
    <person id="ped70" depart="560.00">
        <walk from="-114" to="-254"/>
    </person>
    <person id="ped71" depart="568.00">
        <walk from="-88" to="204"/>
    </person>
    <person id="ped72" depart="576.00">
        <walk from="-5" to="-254"/>
    </person>
    <person id="ped73" depart="584.00">
        <walk from="-96" to="88"/>
    </person>
    <person id="ped74" depart="592.00">
        <walk from="17" to="88"/>
    </person>
    <person id="ped75" depart="600.00">
        <walk from="-17" to="96"/>
    </person>
    <person id="ped76" depart="608.00">
        <walk from="5" to="204"/>
    </person>
    <person id="ped77" depart="616.00">
        <walk from="17" to="17"/>
    </person>
    <person id="ped78" depart="624.00">
        <walk from="571" to="-211"/>
    </person>
    <person id="ped79" depart="632.00">
        <walk from="244" to="204"/>
    </person>
    <person id="ped80" depart="640.00">
        <walk from="-410" to="288"/>
    </person>
    <person id="ped81" depart="648.00">
        <walk from="288" to="-226"/>
    </person>
    <person id="ped82" depart="656.00">
        <walk from="276" to="-88"/>
    </person>
    <person id="ped83" depart="664.00">
        <walk from="-96" to="238"/>
    </person>
    <person id="ped84" depart="672.00">
        <walk from="-204" to="226"/>
    </person>
    <person id="ped85" depart="680.00">
        <walk from="-464" to="464"/>
    </person>
    <person id="ped86" depart="688.00">
        <walk from="-288" to="440"/>
    </person>
    <person id="ped87" depart="696.00">
        <walk from="288" to="238"/>
    </person>
    <person id="ped88" depart="704.00">
        <walk from="464" to="-17"/>
    </person>
    <person id="ped89" depart="712.00">
        <walk from="215" to="226"/>
    </person>
    <person id="ped90" depart="720.00">
        <walk from="254" to="-571"/>
    </person>
    <person id="ped91" depart="728.00">
        <walk from="-211" to="-276"/>
    </person>
    <person id="ped92" depart="736.00">
        <walk from="226" to="-276"/>
    </person>
    <person id="ped93" depart="744.00">
        <walk from="-211" to="-444"/>
    </person>
    <person id="ped94" depart="752.00">
        <walk from="-94" to="17"/>
    </person>
    <person id="ped95" depart="760.00">
        <walk from="-17" to="3"/>
    </person>
    <person id="ped96" depart="768.00">
        <walk from="-440" to="404"/>
    </person>
    <person id="ped97" depart="776.00">
        <walk from="-114" to="88"/>
    </person>
    <person id="ped98" depart="784.00">
        <walk from="215" to="94"/>
    </person>
    <person id="ped99" depart="792.00">
        <walk from="96" to="440"/>
    </person>
    <person id="ped100" depart="800.00">
        <walk from="-226" to="-444"/>
    </person>
    <person id="ped101" depart="808.00">
        <walk from="-288" to="3"/>
    </person>
    <person id="ped102" depart="816.00">
        <walk from="-276" to="-288"/>
    </person>
    <person id="ped103" depart="824.00">
        <walk from="-226" to="-238"/>
    </person>
    <person id="ped104" depart="832.00">
        <walk from="71" to="94"/>
    </person>
    <person id="ped105" depart="840.00">
        <walk from="-464" to="294"/>
    </person>
    <person id="ped106" depart="848.00">
        <walk from="-94" to="17"/>
    </person>
    <person id="ped107" depart="856.00">
        <walk from="-464" to="238"/>
    </person>
    <person id="ped108" depart="864.00">
        <walk from="-288" to="-294"/>
    </person>
    <person id="ped109" depart="872.00">
        <walk from="114" to="-276"/>
    </person>
    <person id="ped110" depart="880.00">
        <walk from="-71" to="88"/>
    </person>
    <person id="ped111" depart="888.00">
        <walk from="-17" to="-226"/>
    </person>
    <person id="ped112" depart="896.00">
        <walk from="-294" to="444"/>
    </person>
</routes>
