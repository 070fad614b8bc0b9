<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T12:08:26.158031+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town01.nod.xml"/>
        <edge-files value="town01.edg.xml"/>
    </input>

    <output>
        <output-file value="town01.net.tmp.xml"/>
    </output>

    <building_defaults>
        <default.junctions.radius value="8"/>
        <default.junctions.type value="traffic_light"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="true"/>
        <tls.green.time value="15"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <random_number>
        <seed value="1"/>
    </random_number>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,500.00,500.00" origBoundary="0.00,0.00,500.00,500.00" projParameter="!"/>

    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,111.20 -1.60,88.80"/>
    </edge>
    <edge id=":n01_1" function="internal">
        <lane id=":n01_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,111.20 -0.89,106.24"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,106.24 -0.80,105.60 1.60,101.60 5.60,99.20 11.20,98.40"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,101.60 7.00,102.20 4.00,104.00 2.20,107.00 2.17,107.20"/>
    </edge>
    <edge id=":n01_3" function="internal">
        <lane id=":n01_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,101.60 5.60,100.80 1.60,98.40 -0.80,94.40 -1.03,92.80"/>
    </edge>
    <edge id=":n01_7" function="internal">
        <lane id=":n01_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,107.20 1.60,111.20"/>
    </edge>
    <edge id=":n01_8" function="internal">
        <lane id=":n01_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,92.80 -1.60,88.80"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,88.80 2.20,93.00 4.00,96.00 7.00,97.80 7.20,97.83"/>
    </edge>
    <edge id=":n01_5" function="internal">
        <lane id=":n01_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,88.80 1.60,111.20"/>
    </edge>
    <edge id=":n01_9" function="internal">
        <lane id=":n01_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,97.83 11.20,98.40"/>
    </edge>
    <edge id=":n01_c0" function="crossing" crossingEdges="n01ton02 n02ton01">
        <lane id=":n01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,109.20 -3.20,109.20" outlineShape="3.20,111.20 -3.20,111.20 -3.20,107.20 3.94,107.20 3.42,108.76"/>
    </edge>
    <edge id=":n01_c1" function="crossing" crossingEdges="n01ton11 n11ton01">
        <lane id=":n01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,96.80 9.20,103.20" outlineShape="11.20,96.70 11.20,103.30 8.76,103.42 7.20,103.94 7.20,96.06 8.76,96.58"/>
    </edge>
    <edge id=":n01_c2" function="crossing" crossingEdges="n01ton10 n10ton01">
        <lane id=":n01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,90.80 3.20,90.80" outlineShape="-3.20,88.80 3.20,88.80 3.42,91.24 3.94,92.80 -3.20,92.80"/>
    </edge>
    <edge id=":n01_w0" function="walkingarea">
        <lane id=":n01_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,92.80 -3.20,88.80 -5.20,88.80 -5.20,111.20 -3.20,111.20 -3.20,107.20"/>
    </edge>
    <edge id=":n01_w1" function="walkingarea">
        <lane id=":n01_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,111.20 5.20,111.20 11.20,105.20 11.20,103.20 8.76,103.42 6.76,104.09 5.20,105.20 4.09,106.76 3.42,108.76"/>
    </edge>
    <edge id=":n01_w2" function="walkingarea">
        <lane id=":n01_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,96.80 11.20,94.80 5.20,88.80 3.20,88.80 3.42,91.24 4.09,93.24 5.20,94.80 6.76,95.91 8.76,96.58"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,211.20 -1.60,188.80"/>
    </edge>
    <edge id=":n02_1" function="internal">
        <lane id=":n02_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,211.20 -0.89,206.24"/>
    </edge>
    <edge id=":n02_6" function="internal">
        <lane id=":n02_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,206.24 -0.80,205.60 1.60,201.60 5.60,199.20 11.20,198.40"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,201.60 7.00,202.20 4.00,204.00 2.20,207.00 2.17,207.20"/>
    </edge>
    <edge id=":n02_3" function="internal">
        <lane id=":n02_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,201.60 5.60,200.80 1.60,198.40 -0.80,194.40 -1.03,192.80"/>
    </edge>
    <edge id=":n02_7" function="internal">
        <lane id=":n02_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,207.20 1.60,211.20"/>
    </edge>
    <edge id=":n02_8" function="internal">
        <lane id=":n02_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,192.80 -1.60,188.80"/>
    </edge>
    <edge id=":n02_4" function="internal">
        <lane id=":n02_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,188.80 2.20,193.00 4.00,196.00 7.00,197.80 7.20,197.83"/>
    </edge>
    <edge id=":n02_5" function="internal">
        <lane id=":n02_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,188.80 1.60,211.20"/>
    </edge>
    <edge id=":n02_9" function="internal">
        <lane id=":n02_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,197.83 11.20,198.40"/>
    </edge>
    <edge id=":n02_c0" function="crossing" crossingEdges="n02ton03 n03ton02">
        <lane id=":n02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,209.20 -3.20,209.20" outlineShape="3.20,211.20 -3.20,211.20 -3.20,207.20 3.94,207.20 3.42,208.76"/>
    </edge>
    <edge id=":n02_c1" function="crossing" crossingEdges="n02ton12 n12ton02">
        <lane id=":n02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,196.80 9.20,203.20" outlineShape="11.20,196.70 11.20,203.30 8.76,203.42 7.20,203.94 7.20,196.06 8.76,196.58"/>
    </edge>
    <edge id=":n02_c2" function="crossing" crossingEdges="n02ton01 n01ton02">
        <lane id=":n02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,190.80 3.20,190.80" outlineShape="-3.20,188.80 3.20,188.80 3.42,191.24 3.94,192.80 -3.20,192.80"/>
    </edge>
    <edge id=":n02_w0" function="walkingarea">
        <lane id=":n02_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,192.80 -3.20,188.80 -5.20,188.80 -5.20,211.20 -3.20,211.20 -3.20,207.20"/>
    </edge>
    <edge id=":n02_w1" function="walkingarea">
        <lane id=":n02_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,211.20 5.20,211.20 11.20,205.20 11.20,203.20 8.76,203.42 6.76,204.09 5.20,205.20 4.09,206.76 3.42,208.76"/>
    </edge>
    <edge id=":n02_w2" function="walkingarea">
        <lane id=":n02_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,196.80 11.20,194.80 5.20,188.80 3.20,188.80 3.42,191.24 4.09,193.24 5.20,194.80 6.76,195.91 8.76,196.58"/>
    </edge>
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,311.20 -1.60,288.80"/>
    </edge>
    <edge id=":n03_1" function="internal">
        <lane id=":n03_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,311.20 -0.89,306.24"/>
    </edge>
    <edge id=":n03_6" function="internal">
        <lane id=":n03_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,306.24 -0.80,305.60 1.60,301.60 5.60,299.20 11.20,298.40"/>
    </edge>
    <edge id=":n03_2" function="internal">
        <lane id=":n03_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,301.60 7.00,302.20 4.00,304.00 2.20,307.00 2.17,307.20"/>
    </edge>
    <edge id=":n03_3" function="internal">
        <lane id=":n03_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,301.60 5.60,300.80 1.60,298.40 -0.80,294.40 -1.03,292.80"/>
    </edge>
    <edge id=":n03_7" function="internal">
        <lane id=":n03_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,307.20 1.60,311.20"/>
    </edge>
    <edge id=":n03_8" function="internal">
        <lane id=":n03_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,292.80 -1.60,288.80"/>
    </edge>
    <edge id=":n03_4" function="internal">
        <lane id=":n03_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,288.80 2.20,293.00 4.00,296.00 7.00,297.80 7.20,297.83"/>
    </edge>
    <edge id=":n03_5" function="internal">
        <lane id=":n03_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,288.80 1.60,311.20"/>
    </edge>
    <edge id=":n03_9" function="internal">
        <lane id=":n03_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,297.83 11.20,298.40"/>
    </edge>
    <edge id=":n03_c0" function="crossing" crossingEdges="n03ton04 n04ton03">
        <lane id=":n03_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,309.20 -3.20,309.20" outlineShape="3.20,311.20 -3.20,311.20 -3.20,307.20 3.94,307.20 3.42,308.76"/>
    </edge>
    <edge id=":n03_c1" function="crossing" crossingEdges="n03ton13 n13ton03">
        <lane id=":n03_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,296.80 9.20,303.20" outlineShape="11.20,296.80 11.20,303.20 8.76,303.42 7.20,303.94 7.20,296.06 8.76,296.58"/>
    </edge>
    <edge id=":n03_c2" function="crossing" crossingEdges="n03ton02 n02ton03">
        <lane id=":n03_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,290.80 3.20,290.80" outlineShape="-3.20,288.80 3.20,288.80 3.42,291.24 3.94,292.80 -3.20,292.80"/>
    </edge>
    <edge id=":n03_w0" function="walkingarea">
        <lane id=":n03_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,292.80 -3.20,288.80 -5.20,288.80 -5.20,311.20 -3.20,311.20 -3.20,307.20"/>
    </edge>
    <edge id=":n03_w1" function="walkingarea">
        <lane id=":n03_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,311.20 5.20,311.20 11.20,305.20 11.20,303.20 8.76,303.42 6.76,304.09 5.20,305.20 4.09,306.76 3.42,308.76"/>
    </edge>
    <edge id=":n03_w2" function="walkingarea">
        <lane id=":n03_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,296.80 11.20,294.80 5.20,288.80 3.20,288.80 3.42,291.24 4.09,293.24 5.20,294.80 6.76,295.91 8.76,296.58"/>
    </edge>
    <edge id=":n04_0" function="internal">
        <lane id=":n04_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,411.20 -1.60,388.80"/>
    </edge>
    <edge id=":n04_1" function="internal">
        <lane id=":n04_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,411.20 -0.89,406.24"/>
    </edge>
    <edge id=":n04_6" function="internal">
        <lane id=":n04_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,406.24 -0.80,405.60 1.60,401.60 5.60,399.20 11.20,398.40"/>
    </edge>
    <edge id=":n04_2" function="internal">
        <lane id=":n04_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,401.60 7.00,402.20 4.00,404.00 2.20,407.00 2.17,407.20"/>
    </edge>
    <edge id=":n04_3" function="internal">
        <lane id=":n04_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,401.60 5.60,400.80 1.60,398.40 -0.80,394.40 -1.03,392.80"/>
    </edge>
    <edge id=":n04_7" function="internal">
        <lane id=":n04_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,407.20 1.60,411.20"/>
    </edge>
    <edge id=":n04_8" function="internal">
        <lane id=":n04_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,392.80 -1.60,388.80"/>
    </edge>
    <edge id=":n04_4" function="internal">
        <lane id=":n04_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,388.80 2.20,393.00 4.00,396.00 7.00,397.80 7.20,397.83"/>
    </edge>
    <edge id=":n04_5" function="internal">
        <lane id=":n04_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,388.80 1.60,411.20"/>
    </edge>
    <edge id=":n04_9" function="internal">
        <lane id=":n04_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,397.83 11.20,398.40"/>
    </edge>
    <edge id=":n04_c0" function="crossing" crossingEdges="n04ton15 n15ton04">
        <lane id=":n04_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,409.20 -3.20,409.20" outlineShape="3.20,411.20 -3.20,411.20 -3.20,407.20 3.94,407.20 3.42,408.76"/>
    </edge>
    <edge id=":n04_c1" function="crossing" crossingEdges="n04ton14 n14ton04">
        <lane id=":n04_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,396.80 9.20,403.20" outlineShape="11.20,396.80 11.20,403.20 8.76,403.42 7.20,403.94 7.20,396.06 8.76,396.58"/>
    </edge>
    <edge id=":n04_c2" function="crossing" crossingEdges="n04ton03 n03ton04">
        <lane id=":n04_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,390.80 3.20,390.80" outlineShape="-3.20,388.80 3.20,388.80 3.42,391.24 3.94,392.80 -3.20,392.80"/>
    </edge>
    <edge id=":n04_w0" function="walkingarea">
        <lane id=":n04_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,392.80 -3.20,388.80 -5.20,388.80 -5.20,411.20 -3.20,411.20 -3.20,407.20"/>
    </edge>
    <edge id=":n04_w1" function="walkingarea">
        <lane id=":n04_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,411.20 5.20,411.20 11.20,405.20 11.20,403.20 8.76,403.42 6.76,404.09 5.20,405.20 4.09,406.76 3.42,408.76"/>
    </edge>
    <edge id=":n04_w2" function="walkingarea">
        <lane id=":n04_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,396.80 11.20,394.80 5.20,388.80 3.20,388.80 3.42,391.24 4.09,393.24 5.20,394.80 6.76,395.91 8.76,396.58"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,11.20 97.80,7.00 96.00,4.00 93.00,2.20 92.80,2.17"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="98.40,11.20 99.20,5.60 101.60,1.60 105.60,-0.80 107.20,-1.03"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,2.17 88.80,1.60"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="107.20,-1.03 111.20,-1.60"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,1.60 107.00,2.20 104.00,4.00 102.20,7.00 102.17,7.20"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,1.60 88.80,1.60"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,7.20 101.60,11.20"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,-1.60 111.20,-1.60"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,-1.60 93.76,-0.89"/>
    </edge>
    <edge id=":n10_9" function="internal">
        <lane id=":n10_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,-0.89 94.40,-0.80 98.40,1.60 100.80,5.60 101.60,11.20"/>
    </edge>
    <edge id=":n10_c0" function="crossing" crossingEdges="n10ton11 n11ton10">
        <lane id=":n10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,9.20 96.80,9.20" outlineShape="103.30,11.20 96.70,11.20 96.58,8.76 96.06,7.20 103.94,7.20 103.42,8.76"/>
    </edge>
    <edge id=":n10_c1" function="crossing" crossingEdges="n10ton20 n20ton10">
        <lane id=":n10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,-3.20 109.20,3.20" outlineShape="111.20,-3.20 111.20,3.20 108.76,3.42 107.20,3.94 107.20,-3.20"/>
    </edge>
    <edge id=":n10_c2" function="crossing" crossingEdges="n10ton01 n01ton10">
        <lane id=":n10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,3.20 90.80,-3.20" outlineShape="88.80,3.20 88.80,-3.20 92.80,-3.20 92.80,3.94 91.24,3.42"/>
    </edge>
    <edge id=":n10_w0" function="walkingarea">
        <lane id=":n10_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,3.20 88.80,5.20 94.80,11.20 96.80,11.20 96.58,8.76 95.91,6.76 94.80,5.20 93.24,4.09 91.24,3.42"/>
    </edge>
    <edge id=":n10_w1" function="walkingarea">
        <lane id=":n10_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,11.20 105.20,11.20 111.20,5.20 111.20,3.20 108.76,3.42 106.76,4.09 105.20,5.20 104.09,6.76 103.42,8.76"/>
    </edge>
    <edge id=":n10_w2" function="walkingarea">
        <lane id=":n10_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="107.20,-3.20 111.20,-3.20 111.20,-5.20 88.80,-5.20 88.80,-3.20 92.80,-3.20"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,111.20 97.80,107.00 96.00,104.00 93.00,102.20 92.80,102.17"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,111.20 98.40,88.80"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,111.20 99.11,106.24"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,102.17 88.80,101.60"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,106.24 99.20,105.60 101.60,101.60 105.60,99.20 111.20,98.40"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,101.60 107.00,102.20 104.00,104.00 102.20,107.00 102.17,107.20"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,101.60 88.80,101.60"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,101.60 106.24,100.89"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,107.20 101.60,111.20"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,100.89 105.60,100.80 101.60,98.40 99.20,94.40 98.40,88.80"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,88.80 102.20,93.00 104.00,96.00 107.00,97.80 107.20,97.83"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,88.80 101.60,111.20"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,88.80 100.89,93.76"/>
    </edge>
    <edge id=":n11_16" function="internal">
        <lane id=":n11_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,97.83 111.20,98.40"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,93.76 100.80,94.40 98.40,98.40 94.40,100.80 88.80,101.60"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,98.40 93.00,97.80 96.00,96.00 97.80,93.00 97.83,92.80"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,98.40 111.20,98.40"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,98.40 93.76,99.11"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,92.80 98.40,88.80"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,99.11 94.40,99.20 98.40,101.60 100.80,105.60 101.60,111.20"/>
    </edge>
    <edge id=":n11_c0" function="crossing" crossingEdges="n11ton12 n12ton11">
        <lane id=":n11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,109.20 96.80,109.20" outlineShape="103.30,111.20 96.70,111.20 96.58,108.76 96.06,107.20 103.94,107.20 103.42,108.76"/>
    </edge>
    <edge id=":n11_c1" function="crossing" crossingEdges="n11ton21 n21ton11">
        <lane id=":n11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,96.80 109.20,103.20" outlineShape="111.20,96.70 111.20,103.30 108.76,103.42 107.20,103.94 107.20,96.06 108.76,96.58"/>
    </edge>
    <edge id=":n11_c2" function="crossing" crossingEdges="n11ton10 n10ton11">
        <lane id=":n11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,90.80 103.20,90.80" outlineShape="96.70,88.80 103.30,88.80 103.42,91.24 103.94,92.80 96.06,92.80 96.58,91.24"/>
    </edge>
    <edge id=":n11_c3" function="crossing" crossingEdges="n11ton01 n01ton11">
        <lane id=":n11_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,103.20 90.80,96.80" outlineShape="88.80,103.30 88.80,96.70 91.24,96.58 92.80,96.06 92.80,103.94 91.24,103.42"/>
    </edge>
    <edge id=":n11_w0" function="walkingarea">
        <lane id=":n11_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,103.20 88.80,105.20 94.80,111.20 96.80,111.20 96.58,108.76 95.91,106.76 94.80,105.20 93.24,104.09 91.24,103.42"/>
    </edge>
    <edge id=":n11_w1" function="walkingarea">
        <lane id=":n11_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,111.20 105.20,111.20 111.20,105.20 111.20,103.20 108.76,103.42 106.76,104.09 105.20,105.20 104.09,106.76 103.42,108.76"/>
    </edge>
    <edge id=":n11_w2" function="walkingarea">
        <lane id=":n11_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,96.80 111.20,94.80 105.20,88.80 103.20,88.80 103.42,91.24 104.09,93.24 105.20,94.80 106.76,95.91 108.76,96.58"/>
    </edge>
    <edge id=":n11_w3" function="walkingarea">
        <lane id=":n11_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,88.80 94.80,88.80 88.80,94.80 88.80,96.80 91.24,96.58 93.24,95.91 94.80,94.80 95.91,93.24 96.58,91.24"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,211.20 97.80,207.00 96.00,204.00 93.00,202.20 92.80,202.17"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,211.20 98.40,188.80"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,211.20 99.11,206.24"/>
    </edge>
    <edge id=":n12_12" function="internal">
        <lane id=":n12_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,202.17 88.80,201.60"/>
    </edge>
    <edge id=":n12_13" function="internal">
        <lane id=":n12_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,206.24 99.20,205.60 101.60,201.60 105.60,199.20 111.20,198.40"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,201.60 107.00,202.20 104.00,204.00 102.20,207.00 102.17,207.20"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,201.60 88.80,201.60"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,201.60 106.24,200.89"/>
    </edge>
    <edge id=":n12_14" function="internal">
        <lane id=":n12_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,207.20 101.60,211.20"/>
    </edge>
    <edge id=":n12_15" function="internal">
        <lane id=":n12_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,200.89 105.60,200.80 101.60,198.40 99.20,194.40 98.40,188.80"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,188.80 102.20,193.00 104.00,196.00 107.00,197.80 107.20,197.83"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,188.80 101.60,211.20"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,188.80 100.89,193.76"/>
    </edge>
    <edge id=":n12_16" function="internal">
        <lane id=":n12_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,197.83 111.20,198.40"/>
    </edge>
    <edge id=":n12_17" function="internal">
        <lane id=":n12_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,193.76 100.80,194.40 98.40,198.40 94.40,200.80 88.80,201.60"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,198.40 93.00,197.80 96.00,196.00 97.80,193.00 97.83,192.80"/>
    </edge>
    <edge id=":n12_10" function="internal">
        <lane id=":n12_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,198.40 111.20,198.40"/>
    </edge>
    <edge id=":n12_11" function="internal">
        <lane id=":n12_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,198.40 93.76,199.11"/>
    </edge>
    <edge id=":n12_18" function="internal">
        <lane id=":n12_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,192.80 98.40,188.80"/>
    </edge>
    <edge id=":n12_19" function="internal">
        <lane id=":n12_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,199.11 94.40,199.20 98.40,201.60 100.80,205.60 101.60,211.20"/>
    </edge>
    <edge id=":n12_c0" function="crossing" crossingEdges="n12ton13 n13ton12">
        <lane id=":n12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,209.20 96.80,209.20" outlineShape="103.30,211.20 96.70,211.20 96.58,208.76 96.06,207.20 103.94,207.20 103.42,208.76"/>
    </edge>
    <edge id=":n12_c1" function="crossing" crossingEdges="n12ton22 n22ton12">
        <lane id=":n12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,196.80 109.20,203.20" outlineShape="111.20,196.70 111.20,203.30 108.76,203.42 107.20,203.94 107.20,196.06 108.76,196.58"/>
    </edge>
    <edge id=":n12_c2" function="crossing" crossingEdges="n12ton11 n11ton12">
        <lane id=":n12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,190.80 103.20,190.80" outlineShape="96.70,188.80 103.30,188.80 103.42,191.24 103.94,192.80 96.06,192.80 96.58,191.24"/>
    </edge>
    <edge id=":n12_c3" function="crossing" crossingEdges="n12ton02 n02ton12">
        <lane id=":n12_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,203.20 90.80,196.80" outlineShape="88.80,203.30 88.80,196.70 91.24,196.58 92.80,196.06 92.80,203.94 91.24,203.42"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,203.20 88.80,205.20 94.80,211.20 96.80,211.20 96.58,208.76 95.91,206.76 94.80,205.20 93.24,204.09 91.24,203.42"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,211.20 105.20,211.20 111.20,205.20 111.20,203.20 108.76,203.42 106.76,204.09 105.20,205.20 104.09,206.76 103.42,208.76"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,196.80 111.20,194.80 105.20,188.80 103.20,188.80 103.42,191.24 104.09,193.24 105.20,194.80 106.76,195.91 108.76,196.58"/>
    </edge>
    <edge id=":n12_w3" function="walkingarea">
        <lane id=":n12_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,188.80 94.80,188.80 88.80,194.80 88.80,196.80 91.24,196.58 93.24,195.91 94.80,194.80 95.91,193.24 96.58,191.24"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,311.20 97.80,307.00 96.00,304.00 93.00,302.20 92.80,302.17"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,311.20 98.40,288.80"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,311.20 99.11,306.24"/>
    </edge>
    <edge id=":n13_12" function="internal">
        <lane id=":n13_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,302.17 88.80,301.60"/>
    </edge>
    <edge id=":n13_13" function="internal">
        <lane id=":n13_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,306.24 99.20,305.60 101.60,301.60 105.60,299.20 111.20,298.40"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,301.60 107.00,302.20 104.00,304.00 102.20,307.00 102.17,307.20"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,301.60 88.80,301.60"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,301.60 106.24,300.89"/>
    </edge>
    <edge id=":n13_14" function="internal">
        <lane id=":n13_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,307.20 101.60,311.20"/>
    </edge>
    <edge id=":n13_15" function="internal">
        <lane id=":n13_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,300.89 105.60,300.80 101.60,298.40 99.20,294.40 98.40,288.80"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,288.80 102.20,293.00 104.00,296.00 107.00,297.80 107.20,297.83"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,288.80 101.60,311.20"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,288.80 100.89,293.76"/>
    </edge>
    <edge id=":n13_16" function="internal">
        <lane id=":n13_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,297.83 111.20,298.40"/>
    </edge>
    <edge id=":n13_17" function="internal">
        <lane id=":n13_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,293.76 100.80,294.40 98.40,298.40 94.40,300.80 88.80,301.60"/>
    </edge>
    <edge id=":n13_9" function="internal">
        <lane id=":n13_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,298.40 93.00,297.80 96.00,296.00 97.80,293.00 97.83,292.80"/>
    </edge>
    <edge id=":n13_10" function="internal">
        <lane id=":n13_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,298.40 111.20,298.40"/>
    </edge>
    <edge id=":n13_11" function="internal">
        <lane id=":n13_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,298.40 93.76,299.11"/>
    </edge>
    <edge id=":n13_18" function="internal">
        <lane id=":n13_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,292.80 98.40,288.80"/>
    </edge>
    <edge id=":n13_19" function="internal">
        <lane id=":n13_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,299.11 94.40,299.20 98.40,301.60 100.80,305.60 101.60,311.20"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="n13ton14 n14ton13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,309.20 96.80,309.20" outlineShape="103.30,311.20 96.70,311.20 96.58,308.76 96.06,307.20 103.94,307.20 103.42,308.76"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="n13ton23 n23ton13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,296.80 109.20,303.20" outlineShape="111.20,296.80 111.20,303.20 108.76,303.42 107.20,303.94 107.20,296.06 108.76,296.58"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="n13ton12 n12ton13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,290.80 103.20,290.80" outlineShape="96.70,288.80 103.30,288.80 103.42,291.24 103.94,292.80 96.06,292.80 96.58,291.24"/>
    </edge>
    <edge id=":n13_c3" function="crossing" crossingEdges="n13ton03 n03ton13">
        <lane id=":n13_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,303.20 90.80,296.80" outlineShape="88.80,303.20 88.80,296.80 91.24,296.58 92.80,296.06 92.80,303.94 91.24,303.42"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,303.20 88.80,305.20 94.80,311.20 96.80,311.20 96.58,308.76 95.91,306.76 94.80,305.20 93.24,304.09 91.24,303.42"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,311.20 105.20,311.20 111.20,305.20 111.20,303.20 108.76,303.42 106.76,304.09 105.20,305.20 104.09,306.76 103.42,308.76"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,296.80 111.20,294.80 105.20,288.80 103.20,288.80 103.42,291.24 104.09,293.24 105.20,294.80 106.76,295.91 108.76,296.58"/>
    </edge>
    <edge id=":n13_w3" function="walkingarea">
        <lane id=":n13_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,288.80 94.80,288.80 88.80,294.80 88.80,296.80 91.24,296.58 93.24,295.91 94.80,294.80 95.91,293.24 96.58,291.24"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,411.20 97.80,407.00 96.00,404.00 93.00,402.20 92.80,402.17"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,411.20 98.40,388.80"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,411.20 99.11,406.24"/>
    </edge>
    <edge id=":n14_12" function="internal">
        <lane id=":n14_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,402.17 88.80,401.60"/>
    </edge>
    <edge id=":n14_13" function="internal">
        <lane id=":n14_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,406.24 99.20,405.60 101.60,401.60 105.60,399.20 111.20,398.40"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,401.60 107.00,402.20 104.00,404.00 102.20,407.00 102.17,407.20"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,401.60 88.80,401.60"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,401.60 106.24,400.89"/>
    </edge>
    <edge id=":n14_14" function="internal">
        <lane id=":n14_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,407.20 101.60,411.20"/>
    </edge>
    <edge id=":n14_15" function="internal">
        <lane id=":n14_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,400.89 105.60,400.80 101.60,398.40 99.20,394.40 98.40,388.80"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,388.80 102.20,393.00 104.00,396.00 107.00,397.80 107.20,397.83"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,388.80 101.60,411.20"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,388.80 100.89,393.76"/>
    </edge>
    <edge id=":n14_16" function="internal">
        <lane id=":n14_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,397.83 111.20,398.40"/>
    </edge>
    <edge id=":n14_17" function="internal">
        <lane id=":n14_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,393.76 100.80,394.40 98.40,398.40 94.40,400.80 88.80,401.60"/>
    </edge>
    <edge id=":n14_9" function="internal">
        <lane id=":n14_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,398.40 93.00,397.80 96.00,396.00 97.80,393.00 97.83,392.80"/>
    </edge>
    <edge id=":n14_10" function="internal">
        <lane id=":n14_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,398.40 111.20,398.40"/>
    </edge>
    <edge id=":n14_11" function="internal">
        <lane id=":n14_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,398.40 93.76,399.11"/>
    </edge>
    <edge id=":n14_18" function="internal">
        <lane id=":n14_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,392.80 98.40,388.80"/>
    </edge>
    <edge id=":n14_19" function="internal">
        <lane id=":n14_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,399.11 94.40,399.20 98.40,401.60 100.80,405.60 101.60,411.20"/>
    </edge>
    <edge id=":n14_c0" function="crossing" crossingEdges="n14ton15 n15ton14">
        <lane id=":n14_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,409.20 96.80,409.20" outlineShape="103.30,411.20 96.70,411.20 96.58,408.76 96.06,407.20 103.94,407.20 103.42,408.76"/>
    </edge>
    <edge id=":n14_c1" function="crossing" crossingEdges="n14ton24 n24ton14">
        <lane id=":n14_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,396.80 109.20,403.20" outlineShape="111.20,396.80 111.20,403.20 108.76,403.42 107.20,403.94 107.20,396.06 108.76,396.58"/>
    </edge>
    <edge id=":n14_c2" function="crossing" crossingEdges="n14ton13 n13ton14">
        <lane id=":n14_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,390.80 103.20,390.80" outlineShape="96.70,388.80 103.30,388.80 103.42,391.24 103.94,392.80 96.06,392.80 96.58,391.24"/>
    </edge>
    <edge id=":n14_c3" function="crossing" crossingEdges="n14ton04 n04ton14">
        <lane id=":n14_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,403.20 90.80,396.80" outlineShape="88.80,403.20 88.80,396.80 91.24,396.58 92.80,396.06 92.80,403.94 91.24,403.42"/>
    </edge>
    <edge id=":n14_w0" function="walkingarea">
        <lane id=":n14_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,403.20 88.80,405.20 94.80,411.20 96.80,411.20 96.58,408.76 95.91,406.76 94.80,405.20 93.24,404.09 91.24,403.42"/>
    </edge>
    <edge id=":n14_w1" function="walkingarea">
        <lane id=":n14_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,411.20 105.20,411.20 111.20,405.20 111.20,403.20 108.76,403.42 106.76,404.09 105.20,405.20 104.09,406.76 103.42,408.76"/>
    </edge>
    <edge id=":n14_w2" function="walkingarea">
        <lane id=":n14_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,396.80 111.20,394.80 105.20,388.80 103.20,388.80 103.42,391.24 104.09,393.24 105.20,394.80 106.76,395.91 108.76,396.58"/>
    </edge>
    <edge id=":n14_w3" function="walkingarea">
        <lane id=":n14_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,388.80 94.80,388.80 88.80,394.80 88.80,396.80 91.24,396.58 93.24,395.91 94.80,394.80 95.91,393.24 96.58,391.24"/>
    </edge>
    <edge id=":n15_0" function="internal">
        <lane id=":n15_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,501.60 88.80,501.60"/>
    </edge>
    <edge id=":n15_1" function="internal">
        <lane id=":n15_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,501.60 106.24,500.89"/>
    </edge>
    <edge id=":n15_6" function="internal">
        <lane id=":n15_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,500.89 105.60,500.80 101.60,498.40 99.20,494.40 98.40,488.80"/>
    </edge>
    <edge id=":n15_2" function="internal">
        <lane id=":n15_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,488.80 102.20,493.00 104.00,496.00 107.00,497.80 107.20,497.83"/>
    </edge>
    <edge id=":n15_3" function="internal">
        <lane id=":n15_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="101.60,488.80 100.80,494.40 98.40,498.40 94.40,500.80 92.80,501.03"/>
    </edge>
    <edge id=":n15_7" function="internal">
        <lane id=":n15_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,497.83 111.20,498.40"/>
    </edge>
    <edge id=":n15_8" function="internal">
        <lane id=":n15_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="92.80,501.03 88.80,501.60"/>
    </edge>
    <edge id=":n15_4" function="internal">
        <lane id=":n15_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,498.40 93.00,497.80 96.00,496.00 97.80,493.00 97.83,492.80"/>
    </edge>
    <edge id=":n15_5" function="internal">
        <lane id=":n15_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,498.40 111.20,498.40"/>
    </edge>
    <edge id=":n15_9" function="internal">
        <lane id=":n15_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,492.80 98.40,488.80"/>
    </edge>
    <edge id=":n15_c0" function="crossing" crossingEdges="n15ton25 n25ton15">
        <lane id=":n15_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,496.80 109.20,503.20" outlineShape="111.20,496.80 111.20,503.20 107.20,503.20 107.20,496.06 108.76,496.58"/>
    </edge>
    <edge id=":n15_c1" function="crossing" crossingEdges="n15ton14 n14ton15">
        <lane id=":n15_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,490.80 103.20,490.80" outlineShape="96.70,488.80 103.30,488.80 103.42,491.24 103.94,492.80 96.06,492.80 96.58,491.24"/>
    </edge>
    <edge id=":n15_c2" function="crossing" crossingEdges="n15ton04 n04ton15">
        <lane id=":n15_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,503.20 90.80,496.80" outlineShape="88.80,503.20 88.80,496.80 91.24,496.58 92.80,496.06 92.80,503.20"/>
    </edge>
    <edge id=":n15_w0" function="walkingarea">
        <lane id=":n15_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="92.80,503.20 88.80,503.20 88.80,505.20 111.20,505.20 111.20,503.20 107.20,503.20"/>
    </edge>
    <edge id=":n15_w1" function="walkingarea">
        <lane id=":n15_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,496.80 111.20,494.80 105.20,488.80 103.20,488.80 103.42,491.24 104.09,493.24 105.20,494.80 106.76,495.91 108.76,496.58"/>
    </edge>
    <edge id=":n15_w2" function="walkingarea">
        <lane id=":n15_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,488.80 94.80,488.80 88.80,494.80 88.80,496.80 91.24,496.58 93.24,495.91 94.80,494.80 95.91,493.24 96.58,491.24"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,11.20 197.80,7.00 196.00,4.00 193.00,2.20 192.80,2.17"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="198.40,11.20 199.20,5.60 201.60,1.60 205.60,-0.80 207.20,-1.03"/>
    </edge>
    <edge id=":n20_6" function="internal">
        <lane id=":n20_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,2.17 188.80,1.60"/>
    </edge>
    <edge id=":n20_7" function="internal">
        <lane id=":n20_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="207.20,-1.03 211.20,-1.60"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,1.60 207.00,2.20 204.00,4.00 202.20,7.00 202.17,7.20"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,1.60 188.80,1.60"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,7.20 201.60,11.20"/>
    </edge>
    <edge id=":n20_4" function="internal">
        <lane id=":n20_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,-1.60 211.20,-1.60"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,-1.60 193.76,-0.89"/>
    </edge>
    <edge id=":n20_9" function="internal">
        <lane id=":n20_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,-0.89 194.40,-0.80 198.40,1.60 200.80,5.60 201.60,11.20"/>
    </edge>
    <edge id=":n20_c0" function="crossing" crossingEdges="n20ton21 n21ton20">
        <lane id=":n20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,9.20 196.80,9.20" outlineShape="203.30,11.20 196.70,11.20 196.58,8.76 196.06,7.20 203.94,7.20 203.42,8.76"/>
    </edge>
    <edge id=":n20_c1" function="crossing" crossingEdges="n20ton30 n30ton20">
        <lane id=":n20_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,-3.20 209.20,3.20" outlineShape="211.20,-3.20 211.20,3.30 211.20,3.20 208.76,3.42 207.20,3.94 207.20,-3.20"/>
    </edge>
    <edge id=":n20_c2" function="crossing" crossingEdges="n20ton10 n10ton20">
        <lane id=":n20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,3.20 190.80,-3.20" outlineShape="188.80,3.20 188.80,-3.20 192.80,-3.20 192.80,3.94 191.24,3.42"/>
    </edge>
    <edge id=":n20_w0" function="walkingarea">
        <lane id=":n20_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,3.20 188.80,5.20 194.80,11.20 196.80,11.20 196.58,8.76 195.91,6.76 194.80,5.20 193.24,4.09 191.24,3.42"/>
    </edge>
    <edge id=":n20_w1" function="walkingarea">
        <lane id=":n20_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,11.20 205.20,11.20 211.20,5.20 211.20,3.20 208.76,3.42 206.76,4.09 205.20,5.20 204.09,6.76 203.42,8.76"/>
    </edge>
    <edge id=":n20_w2" function="walkingarea">
        <lane id=":n20_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="207.20,-3.20 211.20,-3.20 211.20,-5.20 188.80,-5.20 188.80,-3.20 192.80,-3.20"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,111.20 197.80,107.00 196.00,104.00 193.00,102.20 192.80,102.17"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,111.20 198.40,88.80"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,111.20 199.11,106.24"/>
    </edge>
    <edge id=":n21_12" function="internal">
        <lane id=":n21_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,102.17 188.80,101.60"/>
    </edge>
    <edge id=":n21_13" function="internal">
        <lane id=":n21_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,106.24 199.20,105.60 201.60,101.60 205.60,99.20 211.20,98.40"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,101.60 207.00,102.20 204.00,104.00 202.20,107.00 202.17,107.20"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,101.60 188.80,101.60"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,101.60 206.24,100.89"/>
    </edge>
    <edge id=":n21_14" function="internal">
        <lane id=":n21_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,107.20 201.60,111.20"/>
    </edge>
    <edge id=":n21_15" function="internal">
        <lane id=":n21_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,100.89 205.60,100.80 201.60,98.40 199.20,94.40 198.40,88.80"/>
    </edge>
    <edge id=":n21_6" function="internal">
        <lane id=":n21_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,88.80 202.20,93.00 204.00,96.00 207.00,97.80 207.20,97.83"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,88.80 201.60,111.20"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,88.80 200.89,93.76"/>
    </edge>
    <edge id=":n21_16" function="internal">
        <lane id=":n21_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,97.83 211.20,98.40"/>
    </edge>
    <edge id=":n21_17" function="internal">
        <lane id=":n21_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,93.76 200.80,94.40 198.40,98.40 194.40,100.80 188.80,101.60"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,98.40 193.00,97.80 196.00,96.00 197.80,93.00 197.83,92.80"/>
    </edge>
    <edge id=":n21_10" function="internal">
        <lane id=":n21_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,98.40 211.20,98.40"/>
    </edge>
    <edge id=":n21_11" function="internal">
        <lane id=":n21_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,98.40 193.76,99.11"/>
    </edge>
    <edge id=":n21_18" function="internal">
        <lane id=":n21_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,92.80 198.40,88.80"/>
    </edge>
    <edge id=":n21_19" function="internal">
        <lane id=":n21_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,99.11 194.40,99.20 198.40,101.60 200.80,105.60 201.60,111.20"/>
    </edge>
    <edge id=":n21_c0" function="crossing" crossingEdges="n21ton22 n22ton21">
        <lane id=":n21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,109.20 196.80,109.20" outlineShape="203.30,111.20 196.70,111.20 196.58,108.76 196.06,107.20 203.94,107.20 203.42,108.76"/>
    </edge>
    <edge id=":n21_c1" function="crossing" crossingEdges="n21ton31 n31ton21">
        <lane id=":n21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,96.80 209.20,103.20" outlineShape="211.20,96.70 211.20,103.30 208.76,103.42 207.20,103.94 207.20,96.06 208.76,96.58"/>
    </edge>
    <edge id=":n21_c2" function="crossing" crossingEdges="n21ton20 n20ton21">
        <lane id=":n21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,90.80 203.20,90.80" outlineShape="196.70,88.80 203.30,88.80 203.42,91.24 203.94,92.80 196.06,92.80 196.58,91.24"/>
    </edge>
    <edge id=":n21_c3" function="crossing" crossingEdges="n21ton11 n11ton21">
        <lane id=":n21_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,103.20 190.80,96.80" outlineShape="188.80,103.30 188.80,96.70 191.24,96.58 192.80,96.06 192.80,103.94 191.24,103.42"/>
    </edge>
    <edge id=":n21_w0" function="walkingarea">
        <lane id=":n21_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,103.20 188.80,105.20 194.80,111.20 196.80,111.20 196.58,108.76 195.91,106.76 194.80,105.20 193.24,104.09 191.24,103.42"/>
    </edge>
    <edge id=":n21_w1" function="walkingarea">
        <lane id=":n21_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,111.20 205.20,111.20 211.20,105.20 211.20,103.20 208.76,103.42 206.76,104.09 205.20,105.20 204.09,106.76 203.42,108.76"/>
    </edge>
    <edge id=":n21_w2" function="walkingarea">
        <lane id=":n21_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,96.80 211.20,94.80 205.20,88.80 203.20,88.80 203.42,91.24 204.09,93.24 205.20,94.80 206.76,95.91 208.76,96.58"/>
    </edge>
    <edge id=":n21_w3" function="walkingarea">
        <lane id=":n21_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,88.80 194.80,88.80 188.80,94.80 188.80,96.80 191.24,96.58 193.24,95.91 194.80,94.80 195.91,93.24 196.58,91.24"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,211.20 197.80,207.00 196.00,204.00 193.00,202.20 192.80,202.17"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,211.20 198.40,188.80"/>
    </edge>
    <edge id=":n22_2" function="internal">
        <lane id=":n22_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,211.20 199.11,206.24"/>
    </edge>
    <edge id=":n22_12" function="internal">
        <lane id=":n22_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,202.17 188.80,201.60"/>
    </edge>
    <edge id=":n22_13" function="internal">
        <lane id=":n22_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,206.24 199.20,205.60 201.60,201.60 205.60,199.20 211.20,198.40"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,201.60 207.00,202.20 204.00,204.00 202.20,207.00 202.17,207.20"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,201.60 188.80,201.60"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,201.60 206.24,200.89"/>
    </edge>
    <edge id=":n22_14" function="internal">
        <lane id=":n22_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,207.20 201.60,211.20"/>
    </edge>
    <edge id=":n22_15" function="internal">
        <lane id=":n22_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,200.89 205.60,200.80 201.60,198.40 199.20,194.40 198.40,188.80"/>
    </edge>
    <edge id=":n22_6" function="internal">
        <lane id=":n22_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,188.80 202.20,193.00 204.00,196.00 207.00,197.80 207.20,197.83"/>
    </edge>
    <edge id=":n22_7" function="internal">
        <lane id=":n22_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,188.80 201.60,211.20"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,188.80 200.89,193.76"/>
    </edge>
    <edge id=":n22_16" function="internal">
        <lane id=":n22_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,197.83 211.20,198.40"/>
    </edge>
    <edge id=":n22_17" function="internal">
        <lane id=":n22_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,193.76 200.80,194.40 198.40,198.40 194.40,200.80 188.80,201.60"/>
    </edge>
    <edge id=":n22_9" function="internal">
        <lane id=":n22_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,198.40 193.00,197.80 196.00,196.00 197.80,193.00 197.83,192.80"/>
    </edge>
    <edge id=":n22_10" function="internal">
        <lane id=":n22_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,198.40 211.20,198.40"/>
    </edge>
    <edge id=":n22_11" function="internal">
        <lane id=":n22_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,198.40 193.76,199.11"/>
    </edge>
    <edge id=":n22_18" function="internal">
        <lane id=":n22_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,192.80 198.40,188.80"/>
    </edge>
    <edge id=":n22_19" function="internal">
        <lane id=":n22_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,199.11 194.40,199.20 198.40,201.60 200.80,205.60 201.60,211.20"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="n22ton23 n23ton22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,209.20 196.80,209.20" outlineShape="203.30,211.20 196.70,211.20 196.58,208.76 196.06,207.20 203.94,207.20 203.42,208.76"/>
    </edge>
    <edge id=":n22_c1" function="crossing" crossingEdges="n22ton32 n32ton22">
        <lane id=":n22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,196.80 209.20,203.20" outlineShape="211.20,196.70 211.20,203.30 208.76,203.42 207.20,203.94 207.20,196.06 208.76,196.58"/>
    </edge>
    <edge id=":n22_c2" function="crossing" crossingEdges="n22ton21 n21ton22">
        <lane id=":n22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,190.80 203.20,190.80" outlineShape="196.70,188.80 203.30,188.80 203.42,191.24 203.94,192.80 196.06,192.80 196.58,191.24"/>
    </edge>
    <edge id=":n22_c3" function="crossing" crossingEdges="n22ton12 n12ton22">
        <lane id=":n22_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,203.20 190.80,196.80" outlineShape="188.80,203.30 188.80,196.70 191.24,196.58 192.80,196.06 192.80,203.94 191.24,203.42"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,203.20 188.80,205.20 194.80,211.20 196.80,211.20 196.58,208.76 195.91,206.76 194.80,205.20 193.24,204.09 191.24,203.42"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,211.20 205.20,211.20 211.20,205.20 211.20,203.20 208.76,203.42 206.76,204.09 205.20,205.20 204.09,206.76 203.42,208.76"/>
    </edge>
    <edge id=":n22_w2" function="walkingarea">
        <lane id=":n22_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,196.80 211.20,194.80 205.20,188.80 203.20,188.80 203.42,191.24 204.09,193.24 205.20,194.80 206.76,195.91 208.76,196.58"/>
    </edge>
    <edge id=":n22_w3" function="walkingarea">
        <lane id=":n22_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,188.80 194.80,188.80 188.80,194.80 188.80,196.80 191.24,196.58 193.24,195.91 194.80,194.80 195.91,193.24 196.58,191.24"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,311.20 197.80,307.00 196.00,304.00 193.00,302.20 192.80,302.17"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,311.20 198.40,288.80"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,311.20 199.11,306.24"/>
    </edge>
    <edge id=":n23_12" function="internal">
        <lane id=":n23_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,302.17 188.80,301.60"/>
    </edge>
    <edge id=":n23_13" function="internal">
        <lane id=":n23_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,306.24 199.20,305.60 201.60,301.60 205.60,299.20 211.20,298.40"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,301.60 207.00,302.20 204.00,304.00 202.20,307.00 202.17,307.20"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,301.60 188.80,301.60"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,301.60 206.24,300.89"/>
    </edge>
    <edge id=":n23_14" function="internal">
        <lane id=":n23_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,307.20 201.60,311.20"/>
    </edge>
    <edge id=":n23_15" function="internal">
        <lane id=":n23_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,300.89 205.60,300.80 201.60,298.40 199.20,294.40 198.40,288.80"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,288.80 202.20,293.00 204.00,296.00 207.00,297.80 207.20,297.83"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,288.80 201.60,311.20"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,288.80 200.89,293.76"/>
    </edge>
    <edge id=":n23_16" function="internal">
        <lane id=":n23_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,297.83 211.20,298.40"/>
    </edge>
    <edge id=":n23_17" function="internal">
        <lane id=":n23_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,293.76 200.80,294.40 198.40,298.40 194.40,300.80 188.80,301.60"/>
    </edge>
    <edge id=":n23_9" function="internal">
        <lane id=":n23_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,298.40 193.00,297.80 196.00,296.00 197.80,293.00 197.83,292.80"/>
    </edge>
    <edge id=":n23_10" function="internal">
        <lane id=":n23_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,298.40 211.20,298.40"/>
    </edge>
    <edge id=":n23_11" function="internal">
        <lane id=":n23_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,298.40 193.76,299.11"/>
    </edge>
    <edge id=":n23_18" function="internal">
        <lane id=":n23_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,292.80 198.40,288.80"/>
    </edge>
    <edge id=":n23_19" function="internal">
        <lane id=":n23_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,299.11 194.40,299.20 198.40,301.60 200.80,305.60 201.60,311.20"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="n23ton24 n24ton23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,309.20 196.80,309.20" outlineShape="203.30,311.20 196.70,311.20 196.58,308.76 196.06,307.20 203.94,307.20 203.42,308.76"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="n23ton33 n33ton23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,296.80 209.20,303.20" outlineShape="211.20,296.80 211.20,303.20 208.76,303.42 207.20,303.94 207.20,296.06 208.76,296.58"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="n23ton22 n22ton23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,290.80 203.20,290.80" outlineShape="196.70,288.80 203.30,288.80 203.42,291.24 203.94,292.80 196.06,292.80 196.58,291.24"/>
    </edge>
    <edge id=":n23_c3" function="crossing" crossingEdges="n23ton13 n13ton23">
        <lane id=":n23_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,303.20 190.80,296.80" outlineShape="188.80,303.20 188.80,296.80 191.24,296.58 192.80,296.06 192.80,303.94 191.24,303.42"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,303.20 188.80,305.20 194.80,311.20 196.80,311.20 196.58,308.76 195.91,306.76 194.80,305.20 193.24,304.09 191.24,303.42"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,311.20 205.20,311.20 211.20,305.20 211.20,303.20 208.76,303.42 206.76,304.09 205.20,305.20 204.09,306.76 203.42,308.76"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,296.80 211.20,294.80 205.20,288.80 203.20,288.80 203.42,291.24 204.09,293.24 205.20,294.80 206.76,295.91 208.76,296.58"/>
    </edge>
    <edge id=":n23_w3" function="walkingarea">
        <lane id=":n23_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,288.80 194.80,288.80 188.80,294.80 188.80,296.80 191.24,296.58 193.24,295.91 194.80,294.80 195.91,293.24 196.58,291.24"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,411.20 197.80,407.00 196.00,404.00 193.00,402.20 192.80,402.17"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,411.20 198.40,388.80"/>
    </edge>
    <edge id=":n24_2" function="internal">
        <lane id=":n24_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,411.20 199.11,406.24"/>
    </edge>
    <edge id=":n24_12" function="internal">
        <lane id=":n24_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,402.17 188.80,401.60"/>
    </edge>
    <edge id=":n24_13" function="internal">
        <lane id=":n24_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,406.24 199.20,405.60 201.60,401.60 205.60,399.20 211.20,398.40"/>
    </edge>
    <edge id=":n24_3" function="internal">
        <lane id=":n24_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,401.60 207.00,402.20 204.00,404.00 202.20,407.00 202.17,407.20"/>
    </edge>
    <edge id=":n24_4" function="internal">
        <lane id=":n24_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,401.60 188.80,401.60"/>
    </edge>
    <edge id=":n24_5" function="internal">
        <lane id=":n24_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,401.60 206.24,400.89"/>
    </edge>
    <edge id=":n24_14" function="internal">
        <lane id=":n24_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,407.20 201.60,411.20"/>
    </edge>
    <edge id=":n24_15" function="internal">
        <lane id=":n24_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,400.89 205.60,400.80 201.60,398.40 199.20,394.40 198.40,388.80"/>
    </edge>
    <edge id=":n24_6" function="internal">
        <lane id=":n24_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,388.80 202.20,393.00 204.00,396.00 207.00,397.80 207.20,397.83"/>
    </edge>
    <edge id=":n24_7" function="internal">
        <lane id=":n24_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,388.80 201.60,411.20"/>
    </edge>
    <edge id=":n24_8" function="internal">
        <lane id=":n24_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,388.80 200.89,393.76"/>
    </edge>
    <edge id=":n24_16" function="internal">
        <lane id=":n24_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,397.83 211.20,398.40"/>
    </edge>
    <edge id=":n24_17" function="internal">
        <lane id=":n24_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,393.76 200.80,394.40 198.40,398.40 194.40,400.80 188.80,401.60"/>
    </edge>
    <edge id=":n24_9" function="internal">
        <lane id=":n24_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,398.40 193.00,397.80 196.00,396.00 197.80,393.00 197.83,392.80"/>
    </edge>
    <edge id=":n24_10" function="internal">
        <lane id=":n24_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,398.40 211.20,398.40"/>
    </edge>
    <edge id=":n24_11" function="internal">
        <lane id=":n24_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,398.40 193.76,399.11"/>
    </edge>
    <edge id=":n24_18" function="internal">
        <lane id=":n24_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,392.80 198.40,388.80"/>
    </edge>
    <edge id=":n24_19" function="internal">
        <lane id=":n24_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,399.11 194.40,399.20 198.40,401.60 200.80,405.60 201.60,411.20"/>
    </edge>
    <edge id=":n24_c0" function="crossing" crossingEdges="n24ton25 n25ton24">
        <lane id=":n24_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,409.20 196.80,409.20" outlineShape="203.30,411.20 196.70,411.20 196.58,408.76 196.06,407.20 203.94,407.20 203.42,408.76"/>
    </edge>
    <edge id=":n24_c1" function="crossing" crossingEdges="n24ton34 n34ton24">
        <lane id=":n24_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,396.80 209.20,403.20" outlineShape="211.20,396.80 211.20,403.20 208.76,403.42 207.20,403.94 207.20,396.06 208.76,396.58"/>
    </edge>
    <edge id=":n24_c2" function="crossing" crossingEdges="n24ton23 n23ton24">
        <lane id=":n24_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,390.80 203.20,390.80" outlineShape="196.70,388.80 203.30,388.80 203.42,391.24 203.94,392.80 196.06,392.80 196.58,391.24"/>
    </edge>
    <edge id=":n24_c3" function="crossing" crossingEdges="n24ton14 n14ton24">
        <lane id=":n24_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,403.20 190.80,396.80" outlineShape="188.80,403.20 188.80,396.80 191.24,396.58 192.80,396.06 192.80,403.94 191.24,403.42"/>
    </edge>
    <edge id=":n24_w0" function="walkingarea">
        <lane id=":n24_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,403.20 188.80,405.20 194.80,411.20 196.80,411.20 196.58,408.76 195.91,406.76 194.80,405.20 193.24,404.09 191.24,403.42"/>
    </edge>
    <edge id=":n24_w1" function="walkingarea">
        <lane id=":n24_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,411.20 205.20,411.20 211.20,405.20 211.20,403.20 208.76,403.42 206.76,404.09 205.20,405.20 204.09,406.76 203.42,408.76"/>
    </edge>
    <edge id=":n24_w2" function="walkingarea">
        <lane id=":n24_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,396.80 211.20,394.80 205.20,388.80 203.20,388.80 203.42,391.24 204.09,393.24 205.20,394.80 206.76,395.91 208.76,396.58"/>
    </edge>
    <edge id=":n24_w3" function="walkingarea">
        <lane id=":n24_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,388.80 194.80,388.80 188.80,394.80 188.80,396.80 191.24,396.58 193.24,395.91 194.80,394.80 195.91,393.24 196.58,391.24"/>
    </edge>
    <edge id=":n25_0" function="internal">
        <lane id=":n25_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,501.60 188.80,501.60"/>
    </edge>
    <edge id=":n25_1" function="internal">
        <lane id=":n25_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,501.60 206.24,500.89"/>
    </edge>
    <edge id=":n25_6" function="internal">
        <lane id=":n25_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,500.89 205.60,500.80 201.60,498.40 199.20,494.40 198.40,488.80"/>
    </edge>
    <edge id=":n25_2" function="internal">
        <lane id=":n25_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,488.80 202.20,493.00 204.00,496.00 207.00,497.80 207.20,497.83"/>
    </edge>
    <edge id=":n25_3" function="internal">
        <lane id=":n25_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="201.60,488.80 200.80,494.40 198.40,498.40 194.40,500.80 192.80,501.03"/>
    </edge>
    <edge id=":n25_7" function="internal">
        <lane id=":n25_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,497.83 211.20,498.40"/>
    </edge>
    <edge id=":n25_8" function="internal">
        <lane id=":n25_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="192.80,501.03 188.80,501.60"/>
    </edge>
    <edge id=":n25_4" function="internal">
        <lane id=":n25_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,498.40 193.00,497.80 196.00,496.00 197.80,493.00 197.83,492.80"/>
    </edge>
    <edge id=":n25_5" function="internal">
        <lane id=":n25_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,498.40 211.20,498.40"/>
    </edge>
    <edge id=":n25_9" function="internal">
        <lane id=":n25_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,492.80 198.40,488.80"/>
    </edge>
    <edge id=":n25_c0" function="crossing" crossingEdges="n25ton35 n35ton25">
        <lane id=":n25_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,496.80 209.20,503.20" outlineShape="211.20,496.80 211.20,503.20 207.20,503.20 207.20,496.06 208.76,496.58"/>
    </edge>
    <edge id=":n25_c1" function="crossing" crossingEdges="n25ton24 n24ton25">
        <lane id=":n25_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,490.80 203.20,490.80" outlineShape="196.70,488.80 203.30,488.80 203.42,491.24 203.94,492.80 196.06,492.80 196.58,491.24"/>
    </edge>
    <edge id=":n25_c2" function="crossing" crossingEdges="n25ton15 n15ton25">
        <lane id=":n25_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,503.20 190.80,496.80" outlineShape="188.80,503.20 188.80,496.80 191.24,496.58 192.80,496.06 192.80,503.20"/>
    </edge>
    <edge id=":n25_w0" function="walkingarea">
        <lane id=":n25_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="192.80,503.20 188.80,503.20 188.80,505.20 211.20,505.20 211.20,503.20 207.20,503.20"/>
    </edge>
    <edge id=":n25_w1" function="walkingarea">
        <lane id=":n25_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,496.80 211.20,494.80 205.20,488.80 203.20,488.80 203.42,491.24 204.09,493.24 205.20,494.80 206.76,495.91 208.76,496.58"/>
    </edge>
    <edge id=":n25_w2" function="walkingarea">
        <lane id=":n25_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,488.80 194.80,488.80 188.80,494.80 188.80,496.80 191.24,496.58 193.24,495.91 194.80,494.80 195.91,493.24 196.58,491.24"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,11.20 297.80,7.00 296.00,4.00 293.00,2.20 292.80,2.17"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="298.40,11.20 299.20,5.60 301.60,1.60 305.60,-0.80 307.20,-1.03"/>
    </edge>
    <edge id=":n30_6" function="internal">
        <lane id=":n30_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,2.17 288.80,1.60"/>
    </edge>
    <edge id=":n30_7" function="internal">
        <lane id=":n30_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="307.20,-1.03 311.20,-1.60"/>
    </edge>
    <edge id=":n30_2" function="internal">
        <lane id=":n30_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,1.60 307.00,2.20 304.00,4.00 302.20,7.00 302.17,7.20"/>
    </edge>
    <edge id=":n30_3" function="internal">
        <lane id=":n30_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,1.60 288.80,1.60"/>
    </edge>
    <edge id=":n30_8" function="internal">
        <lane id=":n30_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,7.20 301.60,11.20"/>
    </edge>
    <edge id=":n30_4" function="internal">
        <lane id=":n30_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,-1.60 311.20,-1.60"/>
    </edge>
    <edge id=":n30_5" function="internal">
        <lane id=":n30_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,-1.60 293.76,-0.89"/>
    </edge>
    <edge id=":n30_9" function="internal">
        <lane id=":n30_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,-0.89 294.40,-0.80 298.40,1.60 300.80,5.60 301.60,11.20"/>
    </edge>
    <edge id=":n30_c0" function="crossing" crossingEdges="n30ton31 n31ton30">
        <lane id=":n30_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,9.20 296.80,9.20" outlineShape="303.20,11.20 296.80,11.20 296.58,8.76 296.06,7.20 303.94,7.20 303.42,8.76"/>
    </edge>
    <edge id=":n30_c1" function="crossing" crossingEdges="n30ton40 n40ton30">
        <lane id=":n30_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,-3.20 309.20,3.20" outlineShape="311.20,-3.20 311.20,3.30 311.20,3.20 308.76,3.42 307.20,3.94 307.20,-3.20"/>
    </edge>
    <edge id=":n30_c2" function="crossing" crossingEdges="n30ton20 n20ton30">
        <lane id=":n30_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,3.20 290.80,-3.20" outlineShape="288.80,3.20 288.80,-3.20 292.80,-3.20 292.80,3.94 291.24,3.42"/>
    </edge>
    <edge id=":n30_w0" function="walkingarea">
        <lane id=":n30_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,3.20 288.80,5.20 294.80,11.20 296.80,11.20 296.58,8.76 295.91,6.76 294.80,5.20 293.24,4.09 291.24,3.42"/>
    </edge>
    <edge id=":n30_w1" function="walkingarea">
        <lane id=":n30_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,11.20 305.20,11.20 311.20,5.20 311.20,3.20 308.76,3.42 306.76,4.09 305.20,5.20 304.09,6.76 303.42,8.76"/>
    </edge>
    <edge id=":n30_w2" function="walkingarea">
        <lane id=":n30_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="307.20,-3.20 311.20,-3.20 311.20,-5.20 288.80,-5.20 288.80,-3.20 292.80,-3.20"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,111.20 297.80,107.00 296.00,104.00 293.00,102.20 292.80,102.17"/>
    </edge>
    <edge id=":n31_1" function="internal">
        <lane id=":n31_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,111.20 298.40,88.80"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,111.20 299.11,106.24"/>
    </edge>
    <edge id=":n31_12" function="internal">
        <lane id=":n31_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,102.17 288.80,101.60"/>
    </edge>
    <edge id=":n31_13" function="internal">
        <lane id=":n31_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,106.24 299.20,105.60 301.60,101.60 305.60,99.20 311.20,98.40"/>
    </edge>
    <edge id=":n31_3" function="internal">
        <lane id=":n31_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,101.60 307.00,102.20 304.00,104.00 302.20,107.00 302.17,107.20"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,101.60 288.80,101.60"/>
    </edge>
    <edge id=":n31_5" function="internal">
        <lane id=":n31_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,101.60 306.24,100.89"/>
    </edge>
    <edge id=":n31_14" function="internal">
        <lane id=":n31_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,107.20 301.60,111.20"/>
    </edge>
    <edge id=":n31_15" function="internal">
        <lane id=":n31_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,100.89 305.60,100.80 301.60,98.40 299.20,94.40 298.40,88.80"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,88.80 302.20,93.00 304.00,96.00 307.00,97.80 307.20,97.83"/>
    </edge>
    <edge id=":n31_7" function="internal">
        <lane id=":n31_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,88.80 301.60,111.20"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,88.80 300.89,93.76"/>
    </edge>
    <edge id=":n31_16" function="internal">
        <lane id=":n31_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,97.83 311.20,98.40"/>
    </edge>
    <edge id=":n31_17" function="internal">
        <lane id=":n31_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,93.76 300.80,94.40 298.40,98.40 294.40,100.80 288.80,101.60"/>
    </edge>
    <edge id=":n31_9" function="internal">
        <lane id=":n31_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,98.40 293.00,97.80 296.00,96.00 297.80,93.00 297.83,92.80"/>
    </edge>
    <edge id=":n31_10" function="internal">
        <lane id=":n31_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,98.40 311.20,98.40"/>
    </edge>
    <edge id=":n31_11" function="internal">
        <lane id=":n31_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,98.40 293.76,99.11"/>
    </edge>
    <edge id=":n31_18" function="internal">
        <lane id=":n31_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,92.80 298.40,88.80"/>
    </edge>
    <edge id=":n31_19" function="internal">
        <lane id=":n31_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,99.11 294.40,99.20 298.40,101.60 300.80,105.60 301.60,111.20"/>
    </edge>
    <edge id=":n31_c0" function="crossing" crossingEdges="n31ton32 n32ton31">
        <lane id=":n31_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,109.20 296.80,109.20" outlineShape="303.20,111.20 296.80,111.20 296.58,108.76 296.06,107.20 303.94,107.20 303.42,108.76"/>
    </edge>
    <edge id=":n31_c1" function="crossing" crossingEdges="n31ton41 n41ton31">
        <lane id=":n31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,96.80 309.20,103.20" outlineShape="311.20,96.70 311.20,103.30 308.76,103.42 307.20,103.94 307.20,96.06 308.76,96.58"/>
    </edge>
    <edge id=":n31_c2" function="crossing" crossingEdges="n31ton30 n30ton31">
        <lane id=":n31_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,90.80 303.20,90.80" outlineShape="296.80,88.80 303.20,88.80 303.42,91.24 303.94,92.80 296.06,92.80 296.58,91.24"/>
    </edge>
    <edge id=":n31_c3" function="crossing" crossingEdges="n31ton21 n21ton31">
        <lane id=":n31_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,103.20 290.80,96.80" outlineShape="288.80,103.30 288.80,96.70 291.24,96.58 292.80,96.06 292.80,103.94 291.24,103.42"/>
    </edge>
    <edge id=":n31_w0" function="walkingarea">
        <lane id=":n31_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,103.20 288.80,105.20 294.80,111.20 296.80,111.20 296.58,108.76 295.91,106.76 294.80,105.20 293.24,104.09 291.24,103.42"/>
    </edge>
    <edge id=":n31_w1" function="walkingarea">
        <lane id=":n31_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,111.20 305.20,111.20 311.20,105.20 311.20,103.20 308.76,103.42 306.76,104.09 305.20,105.20 304.09,106.76 303.42,108.76"/>
    </edge>
    <edge id=":n31_w2" function="walkingarea">
        <lane id=":n31_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,96.80 311.20,94.80 305.20,88.80 303.20,88.80 303.42,91.24 304.09,93.24 305.20,94.80 306.76,95.91 308.76,96.58"/>
    </edge>
    <edge id=":n31_w3" function="walkingarea">
        <lane id=":n31_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,88.80 294.80,88.80 288.80,94.80 288.80,96.80 291.24,96.58 293.24,95.91 294.80,94.80 295.91,93.24 296.58,91.24"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,211.20 297.80,207.00 296.00,204.00 293.00,202.20 292.80,202.17"/>
    </edge>
    <edge id=":n32_1" function="internal">
        <lane id=":n32_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,211.20 298.40,188.80"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,211.20 299.11,206.24"/>
    </edge>
    <edge id=":n32_12" function="internal">
        <lane id=":n32_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,202.17 288.80,201.60"/>
    </edge>
    <edge id=":n32_13" function="internal">
        <lane id=":n32_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,206.24 299.20,205.60 301.60,201.60 305.60,199.20 311.20,198.40"/>
    </edge>
    <edge id=":n32_3" function="internal">
        <lane id=":n32_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,201.60 307.00,202.20 304.00,204.00 302.20,207.00 302.17,207.20"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,201.60 288.80,201.60"/>
    </edge>
    <edge id=":n32_5" function="internal">
        <lane id=":n32_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,201.60 306.24,200.89"/>
    </edge>
    <edge id=":n32_14" function="internal">
        <lane id=":n32_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,207.20 301.60,211.20"/>
    </edge>
    <edge id=":n32_15" function="internal">
        <lane id=":n32_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,200.89 305.60,200.80 301.60,198.40 299.20,194.40 298.40,188.80"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,188.80 302.20,193.00 304.00,196.00 307.00,197.80 307.20,197.83"/>
    </edge>
    <edge id=":n32_7" function="internal">
        <lane id=":n32_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,188.80 301.60,211.20"/>
    </edge>
    <edge id=":n32_8" function="internal">
        <lane id=":n32_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,188.80 300.89,193.76"/>
    </edge>
    <edge id=":n32_16" function="internal">
        <lane id=":n32_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,197.83 311.20,198.40"/>
    </edge>
    <edge id=":n32_17" function="internal">
        <lane id=":n32_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,193.76 300.80,194.40 298.40,198.40 294.40,200.80 288.80,201.60"/>
    </edge>
    <edge id=":n32_9" function="internal">
        <lane id=":n32_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,198.40 293.00,197.80 296.00,196.00 297.80,193.00 297.83,192.80"/>
    </edge>
    <edge id=":n32_10" function="internal">
        <lane id=":n32_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,198.40 311.20,198.40"/>
    </edge>
    <edge id=":n32_11" function="internal">
        <lane id=":n32_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,198.40 293.76,199.11"/>
    </edge>
    <edge id=":n32_18" function="internal">
        <lane id=":n32_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,192.80 298.40,188.80"/>
    </edge>
    <edge id=":n32_19" function="internal">
        <lane id=":n32_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,199.11 294.40,199.20 298.40,201.60 300.80,205.60 301.60,211.20"/>
    </edge>
    <edge id=":n32_c0" function="crossing" crossingEdges="n32ton33 n33ton32">
        <lane id=":n32_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,209.20 296.80,209.20" outlineShape="303.20,211.20 296.80,211.20 296.58,208.76 296.06,207.20 303.94,207.20 303.42,208.76"/>
    </edge>
    <edge id=":n32_c1" function="crossing" crossingEdges="n32ton42 n42ton32">
        <lane id=":n32_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,196.80 309.20,203.20" outlineShape="311.20,196.70 311.20,203.30 308.76,203.42 307.20,203.94 307.20,196.06 308.76,196.58"/>
    </edge>
    <edge id=":n32_c2" function="crossing" crossingEdges="n32ton31 n31ton32">
        <lane id=":n32_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,190.80 303.20,190.80" outlineShape="296.80,188.80 303.20,188.80 303.42,191.24 303.94,192.80 296.06,192.80 296.58,191.24"/>
    </edge>
    <edge id=":n32_c3" function="crossing" crossingEdges="n32ton22 n22ton32">
        <lane id=":n32_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,203.20 290.80,196.80" outlineShape="288.80,203.30 288.80,196.70 291.24,196.58 292.80,196.06 292.80,203.94 291.24,203.42"/>
    </edge>
    <edge id=":n32_w0" function="walkingarea">
        <lane id=":n32_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,203.20 288.80,205.20 294.80,211.20 296.80,211.20 296.58,208.76 295.91,206.76 294.80,205.20 293.24,204.09 291.24,203.42"/>
    </edge>
    <edge id=":n32_w1" function="walkingarea">
        <lane id=":n32_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,211.20 305.20,211.20 311.20,205.20 311.20,203.20 308.76,203.42 306.76,204.09 305.20,205.20 304.09,206.76 303.42,208.76"/>
    </edge>
    <edge id=":n32_w2" function="walkingarea">
        <lane id=":n32_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,196.80 311.20,194.80 305.20,188.80 303.20,188.80 303.42,191.24 304.09,193.24 305.20,194.80 306.76,195.91 308.76,196.58"/>
    </edge>
    <edge id=":n32_w3" function="walkingarea">
        <lane id=":n32_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,188.80 294.80,188.80 288.80,194.80 288.80,196.80 291.24,196.58 293.24,195.91 294.80,194.80 295.91,193.24 296.58,191.24"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,311.20 297.80,307.00 296.00,304.00 293.00,302.20 292.80,302.17"/>
    </edge>
    <edge id=":n33_1" function="internal">
        <lane id=":n33_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,311.20 298.40,288.80"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,311.20 299.11,306.24"/>
    </edge>
    <edge id=":n33_12" function="internal">
        <lane id=":n33_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,302.17 288.80,301.60"/>
    </edge>
    <edge id=":n33_13" function="internal">
        <lane id=":n33_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,306.24 299.20,305.60 301.60,301.60 305.60,299.20 311.20,298.40"/>
    </edge>
    <edge id=":n33_3" function="internal">
        <lane id=":n33_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,301.60 307.00,302.20 304.00,304.00 302.20,307.00 302.17,307.20"/>
    </edge>
    <edge id=":n33_4" function="internal">
        <lane id=":n33_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,301.60 288.80,301.60"/>
    </edge>
    <edge id=":n33_5" function="internal">
        <lane id=":n33_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,301.60 306.24,300.89"/>
    </edge>
    <edge id=":n33_14" function="internal">
        <lane id=":n33_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,307.20 301.60,311.20"/>
    </edge>
    <edge id=":n33_15" function="internal">
        <lane id=":n33_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,300.89 305.60,300.80 301.60,298.40 299.20,294.40 298.40,288.80"/>
    </edge>
    <edge id=":n33_6" function="internal">
        <lane id=":n33_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,288.80 302.20,293.00 304.00,296.00 307.00,297.80 307.20,297.83"/>
    </edge>
    <edge id=":n33_7" function="internal">
        <lane id=":n33_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,288.80 301.60,311.20"/>
    </edge>
    <edge id=":n33_8" function="internal">
        <lane id=":n33_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,288.80 300.89,293.76"/>
    </edge>
    <edge id=":n33_16" function="internal">
        <lane id=":n33_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,297.83 311.20,298.40"/>
    </edge>
    <edge id=":n33_17" function="internal">
        <lane id=":n33_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,293.76 300.80,294.40 298.40,298.40 294.40,300.80 288.80,301.60"/>
    </edge>
    <edge id=":n33_9" function="internal">
        <lane id=":n33_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,298.40 293.00,297.80 296.00,296.00 297.80,293.00 297.83,292.80"/>
    </edge>
    <edge id=":n33_10" function="internal">
        <lane id=":n33_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,298.40 311.20,298.40"/>
    </edge>
    <edge id=":n33_11" function="internal">
        <lane id=":n33_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,298.40 293.76,299.11"/>
    </edge>
    <edge id=":n33_18" function="internal">
        <lane id=":n33_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,292.80 298.40,288.80"/>
    </edge>
    <edge id=":n33_19" function="internal">
        <lane id=":n33_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,299.11 294.40,299.20 298.40,301.60 300.80,305.60 301.60,311.20"/>
    </edge>
    <edge id=":n33_c0" function="crossing" crossingEdges="n33ton34 n34ton33">
        <lane id=":n33_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,309.20 296.80,309.20" outlineShape="303.20,311.20 296.80,311.20 296.58,308.76 296.06,307.20 303.94,307.20 303.42,308.76"/>
    </edge>
    <edge id=":n33_c1" function="crossing" crossingEdges="n33ton43 n43ton33">
        <lane id=":n33_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,296.80 309.20,303.20" outlineShape="311.20,296.80 311.20,303.20 308.76,303.42 307.20,303.94 307.20,296.06 308.76,296.58"/>
    </edge>
    <edge id=":n33_c2" function="crossing" crossingEdges="n33ton32 n32ton33">
        <lane id=":n33_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,290.80 303.20,290.80" outlineShape="296.80,288.80 303.20,288.80 303.42,291.24 303.94,292.80 296.06,292.80 296.58,291.24"/>
    </edge>
    <edge id=":n33_c3" function="crossing" crossingEdges="n33ton23 n23ton33">
        <lane id=":n33_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,303.20 290.80,296.80" outlineShape="288.80,303.20 288.80,296.80 291.24,296.58 292.80,296.06 292.80,303.94 291.24,303.42"/>
    </edge>
    <edge id=":n33_w0" function="walkingarea">
        <lane id=":n33_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,303.20 288.80,305.20 294.80,311.20 296.80,311.20 296.58,308.76 295.91,306.76 294.80,305.20 293.24,304.09 291.24,303.42"/>
    </edge>
    <edge id=":n33_w1" function="walkingarea">
        <lane id=":n33_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,311.20 305.20,311.20 311.20,305.20 311.20,303.20 308.76,303.42 306.76,304.09 305.20,305.20 304.09,306.76 303.42,308.76"/>
    </edge>
    <edge id=":n33_w2" function="walkingarea">
        <lane id=":n33_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,296.80 311.20,294.80 305.20,288.80 303.20,288.80 303.42,291.24 304.09,293.24 305.20,294.80 306.76,295.91 308.76,296.58"/>
    </edge>
    <edge id=":n33_w3" function="walkingarea">
        <lane id=":n33_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,288.80 294.80,288.80 288.80,294.80 288.80,296.80 291.24,296.58 293.24,295.91 294.80,294.80 295.91,293.24 296.58,291.24"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,411.20 297.80,407.00 296.00,404.00 293.00,402.20 292.80,402.17"/>
    </edge>
    <edge id=":n34_1" function="internal">
        <lane id=":n34_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,411.20 298.40,388.80"/>
    </edge>
    <edge id=":n34_2" function="internal">
        <lane id=":n34_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,411.20 299.11,406.24"/>
    </edge>
    <edge id=":n34_12" function="internal">
        <lane id=":n34_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,402.17 288.80,401.60"/>
    </edge>
    <edge id=":n34_13" function="internal">
        <lane id=":n34_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,406.24 299.20,405.60 301.60,401.60 305.60,399.20 311.20,398.40"/>
    </edge>
    <edge id=":n34_3" function="internal">
        <lane id=":n34_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,401.60 307.00,402.20 304.00,404.00 302.20,407.00 302.17,407.20"/>
    </edge>
    <edge id=":n34_4" function="internal">
        <lane id=":n34_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,401.60 288.80,401.60"/>
    </edge>
    <edge id=":n34_5" function="internal">
        <lane id=":n34_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,401.60 306.24,400.89"/>
    </edge>
    <edge id=":n34_14" function="internal">
        <lane id=":n34_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,407.20 301.60,411.20"/>
    </edge>
    <edge id=":n34_15" function="internal">
        <lane id=":n34_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,400.89 305.60,400.80 301.60,398.40 299.20,394.40 298.40,388.80"/>
    </edge>
    <edge id=":n34_6" function="internal">
        <lane id=":n34_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,388.80 302.20,393.00 304.00,396.00 307.00,397.80 307.20,397.83"/>
    </edge>
    <edge id=":n34_7" function="internal">
        <lane id=":n34_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,388.80 301.60,411.20"/>
    </edge>
    <edge id=":n34_8" function="internal">
        <lane id=":n34_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,388.80 300.89,393.76"/>
    </edge>
    <edge id=":n34_16" function="internal">
        <lane id=":n34_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,397.83 311.20,398.40"/>
    </edge>
    <edge id=":n34_17" function="internal">
        <lane id=":n34_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,393.76 300.80,394.40 298.40,398.40 294.40,400.80 288.80,401.60"/>
    </edge>
    <edge id=":n34_9" function="internal">
        <lane id=":n34_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,398.40 293.00,397.80 296.00,396.00 297.80,393.00 297.83,392.80"/>
    </edge>
    <edge id=":n34_10" function="internal">
        <lane id=":n34_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,398.40 311.20,398.40"/>
    </edge>
    <edge id=":n34_11" function="internal">
        <lane id=":n34_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,398.40 293.76,399.11"/>
    </edge>
    <edge id=":n34_18" function="internal">
        <lane id=":n34_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,392.80 298.40,388.80"/>
    </edge>
    <edge id=":n34_19" function="internal">
        <lane id=":n34_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,399.11 294.40,399.20 298.40,401.60 300.80,405.60 301.60,411.20"/>
    </edge>
    <edge id=":n34_c0" function="crossing" crossingEdges="n34ton35 n35ton34">
        <lane id=":n34_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,409.20 296.80,409.20" outlineShape="303.20,411.20 296.80,411.20 296.58,408.76 296.06,407.20 303.94,407.20 303.42,408.76"/>
    </edge>
    <edge id=":n34_c1" function="crossing" crossingEdges="n34ton44 n44ton34">
        <lane id=":n34_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,396.80 309.20,403.20" outlineShape="311.20,396.80 311.20,403.20 308.76,403.42 307.20,403.94 307.20,396.06 308.76,396.58"/>
    </edge>
    <edge id=":n34_c2" function="crossing" crossingEdges="n34ton33 n33ton34">
        <lane id=":n34_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,390.80 303.20,390.80" outlineShape="296.80,388.80 303.20,388.80 303.42,391.24 303.94,392.80 296.06,392.80 296.58,391.24"/>
    </edge>
    <edge id=":n34_c3" function="crossing" crossingEdges="n34ton24 n24ton34">
        <lane id=":n34_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,403.20 290.80,396.80" outlineShape="288.80,403.20 288.80,396.80 291.24,396.58 292.80,396.06 292.80,403.94 291.24,403.42"/>
    </edge>
    <edge id=":n34_w0" function="walkingarea">
        <lane id=":n34_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,403.20 288.80,405.20 294.80,411.20 296.80,411.20 296.58,408.76 295.91,406.76 294.80,405.20 293.24,404.09 291.24,403.42"/>
    </edge>
    <edge id=":n34_w1" function="walkingarea">
        <lane id=":n34_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,411.20 305.20,411.20 311.20,405.20 311.20,403.20 308.76,403.42 306.76,404.09 305.20,405.20 304.09,406.76 303.42,408.76"/>
    </edge>
    <edge id=":n34_w2" function="walkingarea">
        <lane id=":n34_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,396.80 311.20,394.80 305.20,388.80 303.20,388.80 303.42,391.24 304.09,393.24 305.20,394.80 306.76,395.91 308.76,396.58"/>
    </edge>
    <edge id=":n34_w3" function="walkingarea">
        <lane id=":n34_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,388.80 294.80,388.80 288.80,394.80 288.80,396.80 291.24,396.58 293.24,395.91 294.80,394.80 295.91,393.24 296.58,391.24"/>
    </edge>
    <edge id=":n35_0" function="internal">
        <lane id=":n35_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,501.60 288.80,501.60"/>
    </edge>
    <edge id=":n35_1" function="internal">
        <lane id=":n35_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,501.60 306.24,500.89"/>
    </edge>
    <edge id=":n35_6" function="internal">
        <lane id=":n35_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,500.89 305.60,500.80 301.60,498.40 299.20,494.40 298.40,488.80"/>
    </edge>
    <edge id=":n35_2" function="internal">
        <lane id=":n35_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,488.80 302.20,493.00 304.00,496.00 307.00,497.80 307.20,497.83"/>
    </edge>
    <edge id=":n35_3" function="internal">
        <lane id=":n35_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="301.60,488.80 300.80,494.40 298.40,498.40 294.40,500.80 292.80,501.03"/>
    </edge>
    <edge id=":n35_7" function="internal">
        <lane id=":n35_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,497.83 311.20,498.40"/>
    </edge>
    <edge id=":n35_8" function="internal">
        <lane id=":n35_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="292.80,501.03 288.80,501.60"/>
    </edge>
    <edge id=":n35_4" function="internal">
        <lane id=":n35_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,498.40 293.00,497.80 296.00,496.00 297.80,493.00 297.83,492.80"/>
    </edge>
    <edge id=":n35_5" function="internal">
        <lane id=":n35_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,498.40 311.20,498.40"/>
    </edge>
    <edge id=":n35_9" function="internal">
        <lane id=":n35_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,492.80 298.40,488.80"/>
    </edge>
    <edge id=":n35_c0" function="crossing" crossingEdges="n35ton45 n45ton35">
        <lane id=":n35_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,496.80 309.20,503.20" outlineShape="311.20,496.80 311.20,503.20 307.20,503.20 307.20,496.06 308.76,496.58"/>
    </edge>
    <edge id=":n35_c1" function="crossing" crossingEdges="n35ton34 n34ton35">
        <lane id=":n35_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,490.80 303.20,490.80" outlineShape="296.80,488.80 303.20,488.80 303.42,491.24 303.94,492.80 296.06,492.80 296.58,491.24"/>
    </edge>
    <edge id=":n35_c2" function="crossing" crossingEdges="n35ton25 n25ton35">
        <lane id=":n35_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,503.20 290.80,496.80" outlineShape="288.80,503.20 288.80,496.80 291.24,496.58 292.80,496.06 292.80,503.20"/>
    </edge>
    <edge id=":n35_w0" function="walkingarea">
        <lane id=":n35_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="292.80,503.20 288.80,503.20 288.80,505.20 311.20,505.20 311.20,503.20 307.20,503.20"/>
    </edge>
    <edge id=":n35_w1" function="walkingarea">
        <lane id=":n35_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,496.80 311.20,494.80 305.20,488.80 303.20,488.80 303.42,491.24 304.09,493.24 305.20,494.80 306.76,495.91 308.76,496.58"/>
    </edge>
    <edge id=":n35_w2" function="walkingarea">
        <lane id=":n35_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,488.80 294.80,488.80 288.80,494.80 288.80,496.80 291.24,496.58 293.24,495.91 294.80,494.80 295.91,493.24 296.58,491.24"/>
    </edge>
    <edge id=":n40_0" function="internal">
        <lane id=":n40_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,11.20 397.80,7.00 396.00,4.00 393.00,2.20 392.80,2.17"/>
    </edge>
    <edge id=":n40_1" function="internal">
        <lane id=":n40_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="398.40,11.20 399.20,5.60 401.60,1.60 405.60,-0.80 407.20,-1.03"/>
    </edge>
    <edge id=":n40_6" function="internal">
        <lane id=":n40_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,2.17 388.80,1.60"/>
    </edge>
    <edge id=":n40_7" function="internal">
        <lane id=":n40_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="407.20,-1.03 411.20,-1.60"/>
    </edge>
    <edge id=":n40_2" function="internal">
        <lane id=":n40_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="411.20,1.60 407.00,2.20 404.00,4.00 402.20,7.00 402.17,7.20"/>
    </edge>
    <edge id=":n40_3" function="internal">
        <lane id=":n40_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="411.20,1.60 388.80,1.60"/>
    </edge>
    <edge id=":n40_8" function="internal">
        <lane id=":n40_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="402.17,7.20 401.60,11.20"/>
    </edge>
    <edge id=":n40_4" function="internal">
        <lane id=":n40_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="388.80,-1.60 411.20,-1.60"/>
    </edge>
    <edge id=":n40_5" function="internal">
        <lane id=":n40_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="388.80,-1.60 393.76,-0.89"/>
    </edge>
    <edge id=":n40_9" function="internal">
        <lane id=":n40_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="393.76,-0.89 394.40,-0.80 398.40,1.60 400.80,5.60 401.60,11.20"/>
    </edge>
    <edge id=":n40_c0" function="crossing" crossingEdges="n40ton41 n41ton40">
        <lane id=":n40_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,9.20 396.80,9.20" outlineShape="403.20,11.20 396.80,11.20 396.58,8.76 396.06,7.20 403.94,7.20 403.42,8.76"/>
    </edge>
    <edge id=":n40_c1" function="crossing" crossingEdges="n40ton51 n51ton40">
        <lane id=":n40_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="409.20,-3.20 409.20,3.20" outlineShape="411.20,-3.20 411.20,3.30 411.20,3.20 408.76,3.42 407.20,3.94 407.20,-3.20"/>
    </edge>
    <edge id=":n40_c2" function="crossing" crossingEdges="n40ton30 n30ton40">
        <lane id=":n40_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,3.20 390.80,-3.20" outlineShape="388.80,3.20 388.80,-3.20 392.80,-3.20 392.80,3.94 391.24,3.42"/>
    </edge>
    <edge id=":n40_w0" function="walkingarea">
        <lane id=":n40_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,3.20 388.80,5.20 394.80,11.20 396.80,11.20 396.58,8.76 395.91,6.76 394.80,5.20 393.24,4.09 391.24,3.42"/>
    </edge>
    <edge id=":n40_w1" function="walkingarea">
        <lane id=":n40_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="403.20,11.20 405.20,11.20 411.20,5.20 411.20,3.20 408.76,3.42 406.76,4.09 405.20,5.20 404.09,6.76 403.42,8.76"/>
    </edge>
    <edge id=":n40_w2" function="walkingarea">
        <lane id=":n40_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="407.20,-3.20 411.20,-3.20 411.20,-5.20 388.80,-5.20 388.80,-3.20 392.80,-3.20"/>
    </edge>
    <edge id=":n41_0" function="internal">
        <lane id=":n41_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,111.20 397.80,107.00 396.00,104.00 393.00,102.20 392.80,102.17"/>
    </edge>
    <edge id=":n41_1" function="internal">
        <lane id=":n41_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,111.20 398.40,88.80"/>
    </edge>
    <edge id=":n41_2" function="internal">
        <lane id=":n41_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="398.40,111.20 399.11,106.24"/>
    </edge>
    <edge id=":n41_12" function="internal">
        <lane id=":n41_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,102.17 388.80,101.60"/>
    </edge>
    <edge id=":n41_13" function="internal">
        <lane id=":n41_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="399.11,106.24 399.20,105.60 401.60,101.60 405.60,99.20 411.20,98.40"/>
    </edge>
    <edge id=":n41_3" function="internal">
        <lane id=":n41_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="411.20,101.60 407.00,102.20 404.00,104.00 402.20,107.00 402.17,107.20"/>
    </edge>
    <edge id=":n41_4" function="internal">
        <lane id=":n41_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="411.20,101.60 388.80,101.60"/>
    </edge>
    <edge id=":n41_5" function="internal">
        <lane id=":n41_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="411.20,101.60 406.24,100.89"/>
    </edge>
    <edge id=":n41_14" function="internal">
        <lane id=":n41_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="402.17,107.20 401.60,111.20"/>
    </edge>
    <edge id=":n41_15" function="internal">
        <lane id=":n41_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="406.24,100.89 405.60,100.80 401.60,98.40 399.20,94.40 398.40,88.80"/>
    </edge>
    <edge id=":n41_6" function="internal">
        <lane id=":n41_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="401.60,88.80 402.20,93.00 404.00,96.00 407.00,97.80 407.20,97.83"/>
    </edge>
    <edge id=":n41_7" function="internal">
        <lane id=":n41_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,88.80 401.60,111.20"/>
    </edge>
    <edge id=":n41_8" function="internal">
        <lane id=":n41_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,88.80 400.89,93.76"/>
    </edge>
    <edge id=":n41_16" function="internal">
        <lane id=":n41_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="407.20,97.83 411.20,98.40"/>
    </edge>
    <edge id=":n41_17" function="internal">
        <lane id=":n41_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,93.76 400.80,94.40 398.40,98.40 394.40,100.80 388.80,101.60"/>
    </edge>
    <edge id=":n41_9" function="internal">
        <lane id=":n41_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,98.40 393.00,97.80 396.00,96.00 397.80,93.00 397.83,92.80"/>
    </edge>
    <edge id=":n41_10" function="internal">
        <lane id=":n41_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="388.80,98.40 411.20,98.40"/>
    </edge>
    <edge id=":n41_11" function="internal">
        <lane id=":n41_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="388.80,98.40 393.76,99.11"/>
    </edge>
    <edge id=":n41_18" function="internal">
        <lane id=":n41_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,92.80 398.40,88.80"/>
    </edge>
    <edge id=":n41_19" function="internal">
        <lane id=":n41_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="393.76,99.11 394.40,99.20 398.40,101.60 400.80,105.60 401.60,111.20"/>
    </edge>
    <edge id=":n41_c0" function="crossing" crossingEdges="n41ton42 n42ton41">
        <lane id=":n41_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,109.20 396.80,109.20" outlineShape="403.20,111.20 396.80,111.20 396.58,108.76 396.06,107.20 403.94,107.20 403.42,108.76"/>
    </edge>
    <edge id=":n41_c1" function="crossing" crossingEdges="n41ton51 n51ton41">
        <lane id=":n41_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="409.20,96.80 409.20,103.20" outlineShape="411.20,96.70 411.20,103.30 408.76,103.42 407.20,103.94 407.20,96.06 408.76,96.58"/>
    </edge>
    <edge id=":n41_c2" function="crossing" crossingEdges="n41ton40 n40ton41">
        <lane id=":n41_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,90.80 403.20,90.80" outlineShape="396.80,88.80 403.20,88.80 403.42,91.24 403.94,92.80 396.06,92.80 396.58,91.24"/>
    </edge>
    <edge id=":n41_c3" function="crossing" crossingEdges="n41ton31 n31ton41">
        <lane id=":n41_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,103.20 390.80,96.80" outlineShape="388.80,103.30 388.80,96.70 391.24,96.58 392.80,96.06 392.80,103.94 391.24,103.42"/>
    </edge>
    <edge id=":n41_w0" function="walkingarea">
        <lane id=":n41_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,103.20 388.80,105.20 394.80,111.20 396.80,111.20 396.58,108.76 395.91,106.76 394.80,105.20 393.24,104.09 391.24,103.42"/>
    </edge>
    <edge id=":n41_w1" function="walkingarea">
        <lane id=":n41_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="403.20,111.20 405.20,111.20 411.20,105.20 411.20,103.20 408.76,103.42 406.76,104.09 405.20,105.20 404.09,106.76 403.42,108.76"/>
    </edge>
    <edge id=":n41_w2" function="walkingarea">
        <lane id=":n41_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="411.20,96.80 411.20,94.80 405.20,88.80 403.20,88.80 403.42,91.24 404.09,93.24 405.20,94.80 406.76,95.91 408.76,96.58"/>
    </edge>
    <edge id=":n41_w3" function="walkingarea">
        <lane id=":n41_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,88.80 394.80,88.80 388.80,94.80 388.80,96.80 391.24,96.58 393.24,95.91 394.80,94.80 395.91,93.24 396.58,91.24"/>
    </edge>
    <edge id=":n42_0" function="internal">
        <lane id=":n42_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,211.20 397.80,207.00 396.00,204.00 393.00,202.20 392.80,202.17"/>
    </edge>
    <edge id=":n42_1" function="internal">
        <lane id=":n42_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,211.20 398.40,188.80"/>
    </edge>
    <edge id=":n42_2" function="internal">
        <lane id=":n42_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="398.40,211.20 399.11,206.24"/>
    </edge>
    <edge id=":n42_12" function="internal">
        <lane id=":n42_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,202.17 388.80,201.60"/>
    </edge>
    <edge id=":n42_13" function="internal">
        <lane id=":n42_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="399.11,206.24 399.20,205.60 401.60,201.60 405.60,199.20 411.20,198.40"/>
    </edge>
    <edge id=":n42_3" function="internal">
        <lane id=":n42_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="411.20,201.60 407.00,202.20 404.00,204.00 402.20,207.00 402.17,207.20"/>
    </edge>
    <edge id=":n42_4" function="internal">
        <lane id=":n42_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="411.20,201.60 388.80,201.60"/>
    </edge>
    <edge id=":n42_5" function="internal">
        <lane id=":n42_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="411.20,201.60 406.24,200.89"/>
    </edge>
    <edge id=":n42_14" function="internal">
        <lane id=":n42_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="402.17,207.20 401.60,211.20"/>
    </edge>
    <edge id=":n42_15" function="internal">
        <lane id=":n42_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="406.24,200.89 405.60,200.80 401.60,198.40 399.20,194.40 398.40,188.80"/>
    </edge>
    <edge id=":n42_6" function="internal">
        <lane id=":n42_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="401.60,188.80 402.20,193.00 404.00,196.00 407.00,197.80 407.20,197.83"/>
    </edge>
    <edge id=":n42_7" function="internal">
        <lane id=":n42_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,188.80 401.60,211.20"/>
    </edge>
    <edge id=":n42_8" function="internal">
        <lane id=":n42_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,188.80 400.89,193.76"/>
    </edge>
    <edge id=":n42_16" function="internal">
        <lane id=":n42_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="407.20,197.83 411.20,198.40"/>
    </edge>
    <edge id=":n42_17" function="internal">
        <lane id=":n42_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,193.76 400.80,194.40 398.40,198.40 394.40,200.80 388.80,201.60"/>
    </edge>
    <edge id=":n42_9" function="internal">
        <lane id=":n42_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,198.40 393.00,197.80 396.00,196.00 397.80,193.00 397.83,192.80"/>
    </edge>
    <edge id=":n42_10" function="internal">
        <lane id=":n42_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="388.80,198.40 411.20,198.40"/>
    </edge>
    <edge id=":n42_11" function="internal">
        <lane id=":n42_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="388.80,198.40 393.76,199.11"/>
    </edge>
    <edge id=":n42_18" function="internal">
        <lane id=":n42_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,192.80 398.40,188.80"/>
    </edge>
    <edge id=":n42_19" function="internal">
        <lane id=":n42_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="393.76,199.11 394.40,199.20 398.40,201.60 400.80,205.60 401.60,211.20"/>
    </edge>
    <edge id=":n42_c0" function="crossing" crossingEdges="n42ton43 n43ton42">
        <lane id=":n42_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,209.20 396.80,209.20" outlineShape="403.20,211.20 396.80,211.20 396.58,208.76 396.06,207.20 403.94,207.20 403.42,208.76"/>
    </edge>
    <edge id=":n42_c1" function="crossing" crossingEdges="n42ton52 n52ton42">
        <lane id=":n42_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="409.20,196.80 409.20,203.20" outlineShape="411.20,196.70 411.20,203.30 408.76,203.42 407.20,203.94 407.20,196.06 408.76,196.58"/>
    </edge>
    <edge id=":n42_c2" function="crossing" crossingEdges="n42ton41 n41ton42">
        <lane id=":n42_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,190.80 403.20,190.80" outlineShape="396.80,188.80 403.20,188.80 403.42,191.24 403.94,192.80 396.06,192.80 396.58,191.24"/>
    </edge>
    <edge id=":n42_c3" function="crossing" crossingEdges="n42ton32 n32ton42">
        <lane id=":n42_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,203.20 390.80,196.80" outlineShape="388.80,203.30 388.80,196.70 391.24,196.58 392.80,196.06 392.80,203.94 391.24,203.42"/>
    </edge>
    <edge id=":n42_w0" function="walkingarea">
        <lane id=":n42_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,203.20 388.80,205.20 394.80,211.20 396.80,211.20 396.58,208.76 395.91,206.76 394.80,205.20 393.24,204.09 391.24,203.42"/>
    </edge>
    <edge id=":n42_w1" function="walkingarea">
        <lane id=":n42_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="403.20,211.20 405.20,211.20 411.20,205.20 411.20,203.20 408.76,203.42 406.76,204.09 405.20,205.20 404.09,206.76 403.42,208.76"/>
    </edge>
    <edge id=":n42_w2" function="walkingarea">
        <lane id=":n42_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="411.20,196.80 411.20,194.80 405.20,188.80 403.20,188.80 403.42,191.24 404.09,193.24 405.20,194.80 406.76,195.91 408.76,196.58"/>
    </edge>
    <edge id=":n42_w3" function="walkingarea">
        <lane id=":n42_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,188.80 394.80,188.80 388.80,194.80 388.80,196.80 391.24,196.58 393.24,195.91 394.80,194.80 395.91,193.24 396.58,191.24"/>
    </edge>
    <edge id=":n43_0" function="internal">
        <lane id=":n43_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,311.20 397.80,307.00 396.00,304.00 393.00,302.20 392.80,302.17"/>
    </edge>
    <edge id=":n43_1" function="internal">
        <lane id=":n43_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,311.20 398.40,288.80"/>
    </edge>
    <edge id=":n43_2" function="internal">
        <lane id=":n43_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="398.40,311.20 399.11,306.24"/>
    </edge>
    <edge id=":n43_12" function="internal">
        <lane id=":n43_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,302.17 388.80,301.60"/>
    </edge>
    <edge id=":n43_13" function="internal">
        <lane id=":n43_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="399.11,306.24 399.20,305.60 401.60,301.60 405.60,299.20 411.20,298.40"/>
    </edge>
    <edge id=":n43_3" function="internal">
        <lane id=":n43_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="411.20,301.60 407.00,302.20 404.00,304.00 402.20,307.00 402.17,307.20"/>
    </edge>
    <edge id=":n43_4" function="internal">
        <lane id=":n43_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="411.20,301.60 388.80,301.60"/>
    </edge>
    <edge id=":n43_5" function="internal">
        <lane id=":n43_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="411.20,301.60 406.24,300.89"/>
    </edge>
    <edge id=":n43_14" function="internal">
        <lane id=":n43_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="402.17,307.20 401.60,311.20"/>
    </edge>
    <edge id=":n43_15" function="internal">
        <lane id=":n43_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="406.24,300.89 405.60,300.80 401.60,298.40 399.20,294.40 398.40,288.80"/>
    </edge>
    <edge id=":n43_6" function="internal">
        <lane id=":n43_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="401.60,288.80 402.20,293.00 404.00,296.00 407.00,297.80 407.20,297.83"/>
    </edge>
    <edge id=":n43_7" function="internal">
        <lane id=":n43_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,288.80 401.60,311.20"/>
    </edge>
    <edge id=":n43_8" function="internal">
        <lane id=":n43_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,288.80 400.89,293.76"/>
    </edge>
    <edge id=":n43_16" function="internal">
        <lane id=":n43_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="407.20,297.83 411.20,298.40"/>
    </edge>
    <edge id=":n43_17" function="internal">
        <lane id=":n43_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,293.76 400.80,294.40 398.40,298.40 394.40,300.80 388.80,301.60"/>
    </edge>
    <edge id=":n43_9" function="internal">
        <lane id=":n43_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,298.40 393.00,297.80 396.00,296.00 397.80,293.00 397.83,292.80"/>
    </edge>
    <edge id=":n43_10" function="internal">
        <lane id=":n43_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="388.80,298.40 411.20,298.40"/>
    </edge>
    <edge id=":n43_11" function="internal">
        <lane id=":n43_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="388.80,298.40 393.76,299.11"/>
    </edge>
    <edge id=":n43_18" function="internal">
        <lane id=":n43_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,292.80 398.40,288.80"/>
    </edge>
    <edge id=":n43_19" function="internal">
        <lane id=":n43_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="393.76,299.11 394.40,299.20 398.40,301.60 400.80,305.60 401.60,311.20"/>
    </edge>
    <edge id=":n43_c0" function="crossing" crossingEdges="n43ton44 n44ton43">
        <lane id=":n43_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,309.20 396.80,309.20" outlineShape="403.20,311.20 396.80,311.20 396.58,308.76 396.06,307.20 403.94,307.20 403.42,308.76"/>
    </edge>
    <edge id=":n43_c1" function="crossing" crossingEdges="n43ton53 n53ton43">
        <lane id=":n43_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="409.20,296.80 409.20,303.20" outlineShape="411.20,296.80 411.20,303.20 408.76,303.42 407.20,303.94 407.20,296.06 408.76,296.58"/>
    </edge>
    <edge id=":n43_c2" function="crossing" crossingEdges="n43ton42 n42ton43">
        <lane id=":n43_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,290.80 403.20,290.80" outlineShape="396.80,288.80 403.20,288.80 403.42,291.24 403.94,292.80 396.06,292.80 396.58,291.24"/>
    </edge>
    <edge id=":n43_c3" function="crossing" crossingEdges="n43ton33 n33ton43">
        <lane id=":n43_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,303.20 390.80,296.80" outlineShape="388.80,303.20 388.80,296.80 391.24,296.58 392.80,296.06 392.80,303.94 391.24,303.42"/>
    </edge>
    <edge id=":n43_w0" function="walkingarea">
        <lane id=":n43_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,303.20 388.80,305.20 394.80,311.20 396.80,311.20 396.58,308.76 395.91,306.76 394.80,305.20 393.24,304.09 391.24,303.42"/>
    </edge>
    <edge id=":n43_w1" function="walkingarea">
        <lane id=":n43_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="403.20,311.20 405.20,311.20 411.20,305.20 411.20,303.20 408.76,303.42 406.76,304.09 405.20,305.20 404.09,306.76 403.42,308.76"/>
    </edge>
    <edge id=":n43_w2" function="walkingarea">
        <lane id=":n43_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="411.20,296.80 411.20,294.80 405.20,288.80 403.20,288.80 403.42,291.24 404.09,293.24 405.20,294.80 406.76,295.91 408.76,296.58"/>
    </edge>
    <edge id=":n43_w3" function="walkingarea">
        <lane id=":n43_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,288.80 394.80,288.80 388.80,294.80 388.80,296.80 391.24,296.58 393.24,295.91 394.80,294.80 395.91,293.24 396.58,291.24"/>
    </edge>
    <edge id=":n44_0" function="internal">
        <lane id=":n44_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,411.20 397.80,407.00 396.00,404.00 393.00,402.20 392.80,402.17"/>
    </edge>
    <edge id=":n44_1" function="internal">
        <lane id=":n44_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,411.20 398.40,388.80"/>
    </edge>
    <edge id=":n44_2" function="internal">
        <lane id=":n44_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="398.40,411.20 399.11,406.24"/>
    </edge>
    <edge id=":n44_12" function="internal">
        <lane id=":n44_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,402.17 388.80,401.60"/>
    </edge>
    <edge id=":n44_13" function="internal">
        <lane id=":n44_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="399.11,406.24 399.20,405.60 401.60,401.60 405.60,399.20 411.20,398.40"/>
    </edge>
    <edge id=":n44_3" function="internal">
        <lane id=":n44_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="411.20,401.60 407.00,402.20 404.00,404.00 402.20,407.00 402.17,407.20"/>
    </edge>
    <edge id=":n44_4" function="internal">
        <lane id=":n44_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="411.20,401.60 388.80,401.60"/>
    </edge>
    <edge id=":n44_5" function="internal">
        <lane id=":n44_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="411.20,401.60 406.24,400.89"/>
    </edge>
    <edge id=":n44_14" function="internal">
        <lane id=":n44_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="402.17,407.20 401.60,411.20"/>
    </edge>
    <edge id=":n44_15" function="internal">
        <lane id=":n44_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="406.24,400.89 405.60,400.80 401.60,398.40 399.20,394.40 398.40,388.80"/>
    </edge>
    <edge id=":n44_6" function="internal">
        <lane id=":n44_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="401.60,388.80 402.20,393.00 404.00,396.00 407.00,397.80 407.20,397.83"/>
    </edge>
    <edge id=":n44_7" function="internal">
        <lane id=":n44_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,388.80 401.60,411.20"/>
    </edge>
    <edge id=":n44_8" function="internal">
        <lane id=":n44_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,388.80 400.89,393.76"/>
    </edge>
    <edge id=":n44_16" function="internal">
        <lane id=":n44_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="407.20,397.83 411.20,398.40"/>
    </edge>
    <edge id=":n44_17" function="internal">
        <lane id=":n44_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,393.76 400.80,394.40 398.40,398.40 394.40,400.80 388.80,401.60"/>
    </edge>
    <edge id=":n44_9" function="internal">
        <lane id=":n44_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,398.40 393.00,397.80 396.00,396.00 397.80,393.00 397.83,392.80"/>
    </edge>
    <edge id=":n44_10" function="internal">
        <lane id=":n44_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="388.80,398.40 411.20,398.40"/>
    </edge>
    <edge id=":n44_11" function="internal">
        <lane id=":n44_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="388.80,398.40 393.76,399.11"/>
    </edge>
    <edge id=":n44_18" function="internal">
        <lane id=":n44_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,392.80 398.40,388.80"/>
    </edge>
    <edge id=":n44_19" function="internal">
        <lane id=":n44_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="393.76,399.11 394.40,399.20 398.40,401.60 400.80,405.60 401.60,411.20"/>
    </edge>
    <edge id=":n44_c0" function="crossing" crossingEdges="n44ton45 n45ton44">
        <lane id=":n44_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,409.20 396.80,409.20" outlineShape="403.20,411.20 396.80,411.20 396.58,408.76 396.06,407.20 403.94,407.20 403.42,408.76"/>
    </edge>
    <edge id=":n44_c1" function="crossing" crossingEdges="n44ton54 n54ton44">
        <lane id=":n44_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="409.20,396.80 409.20,403.20" outlineShape="411.20,396.80 411.20,403.20 408.76,403.42 407.20,403.94 407.20,396.06 408.76,396.58"/>
    </edge>
    <edge id=":n44_c2" function="crossing" crossingEdges="n44ton43 n43ton44">
        <lane id=":n44_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,390.80 403.20,390.80" outlineShape="396.80,388.80 403.20,388.80 403.42,391.24 403.94,392.80 396.06,392.80 396.58,391.24"/>
    </edge>
    <edge id=":n44_c3" function="crossing" crossingEdges="n44ton34 n34ton44">
        <lane id=":n44_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,403.20 390.80,396.80" outlineShape="388.80,403.20 388.80,396.80 391.24,396.58 392.80,396.06 392.80,403.94 391.24,403.42"/>
    </edge>
    <edge id=":n44_w0" function="walkingarea">
        <lane id=":n44_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,403.20 388.80,405.20 394.80,411.20 396.80,411.20 396.58,408.76 395.91,406.76 394.80,405.20 393.24,404.09 391.24,403.42"/>
    </edge>
    <edge id=":n44_w1" function="walkingarea">
        <lane id=":n44_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="403.20,411.20 405.20,411.20 411.20,405.20 411.20,403.20 408.76,403.42 406.76,404.09 405.20,405.20 404.09,406.76 403.42,408.76"/>
    </edge>
    <edge id=":n44_w2" function="walkingarea">
        <lane id=":n44_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="411.20,396.80 411.20,394.80 405.20,388.80 403.20,388.80 403.42,391.24 404.09,393.24 405.20,394.80 406.76,395.91 408.76,396.58"/>
    </edge>
    <edge id=":n44_w3" function="walkingarea">
        <lane id=":n44_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,388.80 394.80,388.80 388.80,394.80 388.80,396.80 391.24,396.58 393.24,395.91 394.80,394.80 395.91,393.24 396.58,391.24"/>
    </edge>
    <edge id=":n45_0" function="internal">
        <lane id=":n45_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="411.20,501.60 388.80,501.60"/>
    </edge>
    <edge id=":n45_1" function="internal">
        <lane id=":n45_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="411.20,501.60 406.24,500.89"/>
    </edge>
    <edge id=":n45_6" function="internal">
        <lane id=":n45_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="406.24,500.89 405.60,500.80 401.60,498.40 399.20,494.40 398.40,488.80"/>
    </edge>
    <edge id=":n45_2" function="internal">
        <lane id=":n45_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="401.60,488.80 402.20,493.00 404.00,496.00 407.00,497.80 407.20,497.83"/>
    </edge>
    <edge id=":n45_3" function="internal">
        <lane id=":n45_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="401.60,488.80 400.80,494.40 398.40,498.40 394.40,500.80 392.80,501.03"/>
    </edge>
    <edge id=":n45_7" function="internal">
        <lane id=":n45_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="407.20,497.83 411.20,498.40"/>
    </edge>
    <edge id=":n45_8" function="internal">
        <lane id=":n45_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="392.80,501.03 388.80,501.60"/>
    </edge>
    <edge id=":n45_4" function="internal">
        <lane id=":n45_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,498.40 393.00,497.80 396.00,496.00 397.80,493.00 397.83,492.80"/>
    </edge>
    <edge id=":n45_5" function="internal">
        <lane id=":n45_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="388.80,498.40 411.20,498.40"/>
    </edge>
    <edge id=":n45_9" function="internal">
        <lane id=":n45_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,492.80 398.40,488.80"/>
    </edge>
    <edge id=":n45_c0" function="crossing" crossingEdges="n45ton54 n54ton45">
        <lane id=":n45_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="409.20,496.80 409.20,503.20" outlineShape="411.20,496.80 411.20,503.20 407.20,503.20 407.20,496.06 408.76,496.58"/>
    </edge>
    <edge id=":n45_c1" function="crossing" crossingEdges="n45ton44 n44ton45">
        <lane id=":n45_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,490.80 403.20,490.80" outlineShape="396.80,488.80 403.20,488.80 403.42,491.24 403.94,492.80 396.06,492.80 396.58,491.24"/>
    </edge>
    <edge id=":n45_c2" function="crossing" crossingEdges="n45ton35 n35ton45">
        <lane id=":n45_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,503.20 390.80,496.80" outlineShape="388.80,503.20 388.80,496.80 391.24,496.58 392.80,496.06 392.80,503.20"/>
    </edge>
    <edge id=":n45_w0" function="walkingarea">
        <lane id=":n45_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="392.80,503.20 388.80,503.20 388.80,505.20 411.20,505.20 411.20,503.20 407.20,503.20"/>
    </edge>
    <edge id=":n45_w1" function="walkingarea">
        <lane id=":n45_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="411.20,496.80 411.20,494.80 405.20,488.80 403.20,488.80 403.42,491.24 404.09,493.24 405.20,494.80 406.76,495.91 408.76,496.58"/>
    </edge>
    <edge id=":n45_w2" function="walkingarea">
        <lane id=":n45_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,488.80 394.80,488.80 388.80,494.80 388.80,496.80 391.24,496.58 393.24,495.91 394.80,494.80 395.91,493.24 396.58,491.24"/>
    </edge>
    <edge id=":n51_0" function="internal">
        <lane id=":n51_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="498.40,111.20 497.80,107.00 496.00,104.00 493.00,102.20 492.80,102.17"/>
    </edge>
    <edge id=":n51_1" function="internal">
        <lane id=":n51_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="498.40,111.20 498.40,88.80"/>
    </edge>
    <edge id=":n51_6" function="internal">
        <lane id=":n51_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="492.80,102.17 488.80,101.60"/>
    </edge>
    <edge id=":n51_2" function="internal">
        <lane id=":n51_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="501.60,88.80 501.60,111.20"/>
    </edge>
    <edge id=":n51_3" function="internal">
        <lane id=":n51_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="501.60,88.80 500.89,93.76"/>
    </edge>
    <edge id=":n51_7" function="internal">
        <lane id=":n51_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="500.89,93.76 500.80,94.40 498.40,98.40 494.40,100.80 488.80,101.60"/>
    </edge>
    <edge id=":n51_4" function="internal">
        <lane id=":n51_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="488.80,98.40 493.00,97.80 496.00,96.00 497.80,93.00 497.83,92.80"/>
    </edge>
    <edge id=":n51_5" function="internal">
        <lane id=":n51_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="488.80,98.40 494.40,99.20 498.40,101.60 500.80,105.60 501.03,107.20"/>
    </edge>
    <edge id=":n51_8" function="internal">
        <lane id=":n51_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="497.83,92.80 498.40,88.80"/>
    </edge>
    <edge id=":n51_9" function="internal">
        <lane id=":n51_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="501.03,107.20 501.60,111.20"/>
    </edge>
    <edge id=":n51_c0" function="crossing" crossingEdges="n51ton52 n52ton51">
        <lane id=":n51_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="503.20,109.20 496.80,109.20" outlineShape="503.20,111.20 496.80,111.20 496.58,108.76 496.06,107.20 503.20,107.20"/>
    </edge>
    <edge id=":n51_c1" function="crossing" crossingEdges="n51ton40 n40ton51">
        <lane id=":n51_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="496.80,90.80 503.20,90.80" outlineShape="496.80,88.80 503.20,88.80 503.20,92.80 496.06,92.80 496.58,91.24"/>
    </edge>
    <edge id=":n51_c2" function="crossing" crossingEdges="n51ton41 n41ton51">
        <lane id=":n51_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="490.80,103.20 490.80,96.80" outlineShape="488.80,103.30 488.80,96.70 491.24,96.58 492.80,96.06 492.80,103.94 491.24,103.42"/>
    </edge>
    <edge id=":n51_w0" function="walkingarea">
        <lane id=":n51_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="488.80,103.20 488.80,105.20 494.80,111.20 496.80,111.20 496.58,108.76 495.91,106.76 494.80,105.20 493.24,104.09 491.24,103.42"/>
    </edge>
    <edge id=":n51_w1" function="walkingarea">
        <lane id=":n51_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="503.20,107.20 503.20,111.20 505.20,111.20 505.20,88.80 503.20,88.80 503.20,92.80"/>
    </edge>
    <edge id=":n51_w2" function="walkingarea">
        <lane id=":n51_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="496.80,88.80 494.80,88.80 488.80,94.80 488.80,96.80 491.24,96.58 493.24,95.91 494.80,94.80 495.91,93.24 496.58,91.24"/>
    </edge>
    <edge id=":n52_0" function="internal">
        <lane id=":n52_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="498.40,211.20 497.80,207.00 496.00,204.00 493.00,202.20 492.80,202.17"/>
    </edge>
    <edge id=":n52_1" function="internal">
        <lane id=":n52_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="498.40,211.20 498.40,188.80"/>
    </edge>
    <edge id=":n52_6" function="internal">
        <lane id=":n52_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="492.80,202.17 488.80,201.60"/>
    </edge>
    <edge id=":n52_2" function="internal">
        <lane id=":n52_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="501.60,188.80 501.60,211.20"/>
    </edge>
    <edge id=":n52_3" function="internal">
        <lane id=":n52_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="501.60,188.80 500.89,193.76"/>
    </edge>
    <edge id=":n52_7" function="internal">
        <lane id=":n52_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="500.89,193.76 500.80,194.40 498.40,198.40 494.40,200.80 488.80,201.60"/>
    </edge>
    <edge id=":n52_4" function="internal">
        <lane id=":n52_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="488.80,198.40 493.00,197.80 496.00,196.00 497.80,193.00 497.83,192.80"/>
    </edge>
    <edge id=":n52_5" function="internal">
        <lane id=":n52_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="488.80,198.40 494.40,199.20 498.40,201.60 500.80,205.60 501.03,207.20"/>
    </edge>
    <edge id=":n52_8" function="internal">
        <lane id=":n52_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="497.83,192.80 498.40,188.80"/>
    </edge>
    <edge id=":n52_9" function="internal">
        <lane id=":n52_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="501.03,207.20 501.60,211.20"/>
    </edge>
    <edge id=":n52_c0" function="crossing" crossingEdges="n52ton53 n53ton52">
        <lane id=":n52_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="503.20,209.20 496.80,209.20" outlineShape="503.20,211.20 496.80,211.20 496.58,208.76 496.06,207.20 503.20,207.20"/>
    </edge>
    <edge id=":n52_c1" function="crossing" crossingEdges="n52ton51 n51ton52">
        <lane id=":n52_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="496.80,190.80 503.20,190.80" outlineShape="496.80,188.80 503.20,188.80 503.20,192.80 496.06,192.80 496.58,191.24"/>
    </edge>
    <edge id=":n52_c2" function="crossing" crossingEdges="n52ton42 n42ton52">
        <lane id=":n52_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="490.80,203.20 490.80,196.80" outlineShape="488.80,203.30 488.80,196.70 491.24,196.58 492.80,196.06 492.80,203.94 491.24,203.42"/>
    </edge>
    <edge id=":n52_w0" function="walkingarea">
        <lane id=":n52_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="488.80,203.20 488.80,205.20 494.80,211.20 496.80,211.20 496.58,208.76 495.91,206.76 494.80,205.20 493.24,204.09 491.24,203.42"/>
    </edge>
    <edge id=":n52_w1" function="walkingarea">
        <lane id=":n52_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="503.20,207.20 503.20,211.20 505.20,211.20 505.20,188.80 503.20,188.80 503.20,192.80"/>
    </edge>
    <edge id=":n52_w2" function="walkingarea">
        <lane id=":n52_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="496.80,188.80 494.80,188.80 488.80,194.80 488.80,196.80 491.24,196.58 493.24,195.91 494.80,194.80 495.91,193.24 496.58,191.24"/>
    </edge>
    <edge id=":n53_0" function="internal">
        <lane id=":n53_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="498.40,311.20 497.80,307.00 496.00,304.00 493.00,302.20 492.80,302.17"/>
    </edge>
    <edge id=":n53_1" function="internal">
        <lane id=":n53_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="498.40,311.20 498.40,288.80"/>
    </edge>
    <edge id=":n53_6" function="internal">
        <lane id=":n53_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="492.80,302.17 488.80,301.60"/>
    </edge>
    <edge id=":n53_2" function="internal">
        <lane id=":n53_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="501.60,288.80 501.60,311.20"/>
    </edge>
    <edge id=":n53_3" function="internal">
        <lane id=":n53_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="501.60,288.80 500.89,293.76"/>
    </edge>
    <edge id=":n53_7" function="internal">
        <lane id=":n53_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="500.89,293.76 500.80,294.40 498.40,298.40 494.40,300.80 488.80,301.60"/>
    </edge>
    <edge id=":n53_4" function="internal">
        <lane id=":n53_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="488.80,298.40 493.00,297.80 496.00,296.00 497.80,293.00 497.83,292.80"/>
    </edge>
    <edge id=":n53_5" function="internal">
        <lane id=":n53_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="488.80,298.40 494.40,299.20 498.40,301.60 500.80,305.60 501.03,307.20"/>
    </edge>
    <edge id=":n53_8" function="internal">
        <lane id=":n53_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="497.83,292.80 498.40,288.80"/>
    </edge>
    <edge id=":n53_9" function="internal">
        <lane id=":n53_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="501.03,307.20 501.60,311.20"/>
    </edge>
    <edge id=":n53_c0" function="crossing" crossingEdges="n53ton54 n54ton53">
        <lane id=":n53_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="503.20,309.20 496.80,309.20" outlineShape="503.20,311.20 496.80,311.20 496.58,308.76 496.06,307.20 503.20,307.20"/>
    </edge>
    <edge id=":n53_c1" function="crossing" crossingEdges="n53ton52 n52ton53">
        <lane id=":n53_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="496.80,290.80 503.20,290.80" outlineShape="496.80,288.80 503.20,288.80 503.20,292.80 496.06,292.80 496.58,291.24"/>
    </edge>
    <edge id=":n53_c2" function="crossing" crossingEdges="n53ton43 n43ton53">
        <lane id=":n53_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="490.80,303.20 490.80,296.80" outlineShape="488.80,303.20 488.80,296.80 491.24,296.58 492.80,296.06 492.80,303.94 491.24,303.42"/>
    </edge>
    <edge id=":n53_w0" function="walkingarea">
        <lane id=":n53_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="488.80,303.20 488.80,305.20 494.80,311.20 496.80,311.20 496.58,308.76 495.91,306.76 494.80,305.20 493.24,304.09 491.24,303.42"/>
    </edge>
    <edge id=":n53_w1" function="walkingarea">
        <lane id=":n53_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="503.20,307.20 503.20,311.20 505.20,311.20 505.20,288.80 503.20,288.80 503.20,292.80"/>
    </edge>
    <edge id=":n53_w2" function="walkingarea">
        <lane id=":n53_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="496.80,288.80 494.80,288.80 488.80,294.80 488.80,296.80 491.24,296.58 493.24,295.91 494.80,294.80 495.91,293.24 496.58,291.24"/>
    </edge>
    <edge id=":n54_0" function="internal">
        <lane id=":n54_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="498.40,411.20 497.80,407.00 496.00,404.00 493.00,402.20 492.80,402.17"/>
    </edge>
    <edge id=":n54_1" function="internal">
        <lane id=":n54_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="498.40,411.20 498.40,388.80"/>
    </edge>
    <edge id=":n54_6" function="internal">
        <lane id=":n54_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="492.80,402.17 488.80,401.60"/>
    </edge>
    <edge id=":n54_2" function="internal">
        <lane id=":n54_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="501.60,388.80 501.60,411.20"/>
    </edge>
    <edge id=":n54_3" function="internal">
        <lane id=":n54_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="501.60,388.80 500.89,393.76"/>
    </edge>
    <edge id=":n54_7" function="internal">
        <lane id=":n54_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="500.89,393.76 500.80,394.40 498.40,398.40 494.40,400.80 488.80,401.60"/>
    </edge>
    <edge id=":n54_4" function="internal">
        <lane id=":n54_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="488.80,398.40 493.00,397.80 496.00,396.00 497.80,393.00 497.83,392.80"/>
    </edge>
    <edge id=":n54_5" function="internal">
        <lane id=":n54_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="488.80,398.40 494.40,399.20 498.40,401.60 500.80,405.60 501.03,407.20"/>
    </edge>
    <edge id=":n54_8" function="internal">
        <lane id=":n54_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="497.83,392.80 498.40,388.80"/>
    </edge>
    <edge id=":n54_9" function="internal">
        <lane id=":n54_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="501.03,407.20 501.60,411.20"/>
    </edge>
    <edge id=":n54_c0" function="crossing" crossingEdges="n54ton45 n45ton54">
        <lane id=":n54_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="503.20,409.20 496.80,409.20" outlineShape="503.20,411.20 496.80,411.20 496.58,408.76 496.06,407.20 503.20,407.20"/>
    </edge>
    <edge id=":n54_c1" function="crossing" crossingEdges="n54ton53 n53ton54">
        <lane id=":n54_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="496.80,390.80 503.20,390.80" outlineShape="496.80,388.80 503.20,388.80 503.20,392.80 496.06,392.80 496.58,391.24"/>
    </edge>
    <edge id=":n54_c2" function="crossing" crossingEdges="n54ton44 n44ton54">
        <lane id=":n54_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="490.80,403.20 490.80,396.80" outlineShape="488.80,403.20 488.80,396.80 491.24,396.58 492.80,396.06 492.80,403.94 491.24,403.42"/>
    </edge>
    <edge id=":n54_w0" function="walkingarea">
        <lane id=":n54_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="488.80,403.20 488.80,405.20 494.80,411.20 496.80,411.20 496.58,408.76 495.91,406.76 494.80,405.20 493.24,404.09 491.24,403.42"/>
    </edge>
    <edge id=":n54_w1" function="walkingarea">
        <lane id=":n54_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="503.20,407.20 503.20,411.20 505.20,411.20 505.20,388.80 503.20,388.80 503.20,392.80"/>
    </edge>
    <edge id=":n54_w2" function="walkingarea">
        <lane id=":n54_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="496.80,388.80 494.80,388.80 488.80,394.80 488.80,396.80 491.24,396.58 493.24,395.91 494.80,394.80 495.91,393.24 496.58,391.24"/>
    </edge>

    <edge id="n01ton02" from="n01" to="n02" priority="-1">
        <lane id="n01ton02_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="4.20,111.20 4.20,188.80"/>
        <lane id="n01ton02_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="1.60,111.20 1.60,188.80"/>
    </edge>
    <edge id="n01ton10" from="n01" to="n10" priority="-1" shape="0.00,100.00 0.00,15.00 0.29,12.07 1.14,9.26 2.53,6.67 4.39,4.39 6.67,2.53 9.26,1.14 12.07,0.29 15.00,0.00 100.00,0.00">
        <lane id="n01ton10_0" index="0" allow="pedestrian" speed="11.11" length="175.69" width="2.00" shape="-4.20,88.80 -4.20,14.79 -3.85,11.25 -2.76,7.64 -0.98,4.33 1.40,1.40 4.33,-0.98 7.64,-2.76 11.25,-3.85 14.79,-4.20 88.80,-4.20"/>
        <lane id="n01ton10_1" index="1" disallow="pedestrian" speed="11.11" length="175.69" shape="-1.60,88.80 -1.60,14.92 -1.29,11.76 -0.35,8.64 1.19,5.78 3.25,3.25 5.78,1.19 8.64,-0.35 11.76,-1.29 14.92,-1.60 88.80,-1.60"/>
    </edge>
    <edge id="n01ton11" from="n01" to="n11" priority="-1">
        <lane id="n01ton11_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,95.80 88.80,95.80"/>
        <lane id="n01ton11_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,98.40 88.80,98.40"/>
    </edge>
    <edge id="n02ton01" from="n02" to="n01" priority="-1">
        <lane id="n02ton01_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="-4.20,188.80 -4.20,111.20"/>
        <lane id="n02ton01_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="-1.60,188.80 -1.60,111.20"/>
    </edge>
    <edge id="n02ton03" from="n02" to="n03" priority="-1">
        <lane id="n02ton03_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="4.20,211.20 4.20,288.80"/>
        <lane id="n02ton03_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="1.60,211.20 1.60,288.80"/>
    </edge>
    <edge id="n02ton12" from="n02" to="n12" priority="-1">
        <lane id="n02ton12_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,195.80 88.80,195.80"/>
        <lane id="n02ton12_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,198.40 88.80,198.40"/>
    </edge>
    <edge id="n03ton02" from="n03" to="n02" priority="-1">
        <lane id="n03ton02_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="-4.20,288.80 -4.20,211.20"/>
        <lane id="n03ton02_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="-1.60,288.80 -1.60,211.20"/>
    </edge>
    <edge id="n03ton04" from="n03" to="n04" priority="-1">
        <lane id="n03ton04_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="4.20,311.20 4.20,388.80"/>
        <lane id="n03ton04_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="1.60,311.20 1.60,388.80"/>
    </edge>
    <edge id="n03ton13" from="n03" to="n13" priority="-1">
        <lane id="n03ton13_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,295.80 88.80,295.80"/>
        <lane id="n03ton13_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,298.40 88.80,298.40"/>
    </edge>
    <edge id="n04ton03" from="n04" to="n03" priority="-1">
        <lane id="n04ton03_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="-4.20,388.80 -4.20,311.20"/>
        <lane id="n04ton03_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="-1.60,388.80 -1.60,311.20"/>
    </edge>
    <edge id="n04ton14" from="n04" to="n14" priority="-1">
        <lane id="n04ton14_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,395.80 88.80,395.80"/>
        <lane id="n04ton14_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,398.40 88.80,398.40"/>
    </edge>
    <edge id="n04ton15" from="n04" to="n15" priority="-1" shape="0.00,400.00 0.00,485.00 0.29,487.93 1.14,490.74 2.53,493.33 4.39,495.61 6.67,497.47 9.26,498.86 12.07,499.71 15.00,500.00 100.00,500.00">
        <lane id="n04ton15_0" index="0" allow="pedestrian" speed="11.11" length="166.56" width="2.00" shape="4.20,411.20 4.20,484.79 4.43,487.11 5.04,489.12 6.04,490.99 7.38,492.62 9.01,493.96 10.88,494.96 12.89,495.57 15.21,495.80 88.80,495.80"/>
        <lane id="n04ton15_1" index="1" disallow="pedestrian" speed="11.11" length="166.56" shape="1.60,411.20 1.60,484.92 1.87,487.62 2.63,490.12 3.87,492.44 5.53,494.47 7.56,496.13 9.88,497.37 12.38,498.13 15.08,498.40 88.80,498.40"/>
    </edge>
    <edge id="n10ton01" from="n10" to="n01" priority="-1" shape="100.00,0.00 15.00,0.00 12.07,0.29 9.26,1.14 6.67,2.53 4.39,4.39 2.53,6.67 1.14,9.26 0.29,12.07 0.00,15.00 0.00,100.00">
        <lane id="n10ton01_0" index="0" allow="pedestrian" speed="11.11" length="166.56" width="2.00" shape="88.80,4.20 15.21,4.20 12.89,4.43 10.88,5.04 9.01,6.04 7.38,7.38 6.04,9.01 5.04,10.88 4.43,12.89 4.20,15.21 4.20,88.80"/>
        <lane id="n10ton01_1" index="1" disallow="pedestrian" speed="11.11" length="166.56" shape="88.80,1.60 15.08,1.60 12.38,1.87 9.88,2.63 7.56,3.87 5.53,5.53 3.87,7.56 2.63,9.88 1.87,12.38 1.60,15.08 1.60,88.80"/>
    </edge>
    <edge id="n10ton11" from="n10" to="n11" priority="-1">
        <lane id="n10ton11_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,11.20 104.20,88.80"/>
        <lane id="n10ton11_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,11.20 101.60,88.80"/>
    </edge>
    <edge id="n10ton20" from="n10" to="n20" priority="-1">
        <lane id="n10ton20_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,-4.20 188.80,-4.20"/>
        <lane id="n10ton20_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,-1.60 188.80,-1.60"/>
    </edge>
    <edge id="n11ton01" from="n11" to="n01" priority="-1">
        <lane id="n11ton01_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,104.20 11.20,104.20"/>
        <lane id="n11ton01_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,101.60 11.20,101.60"/>
    </edge>
    <edge id="n11ton10" from="n11" to="n10" priority="-1">
        <lane id="n11ton10_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,88.80 95.80,11.20"/>
        <lane id="n11ton10_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,88.80 98.40,11.20"/>
    </edge>
    <edge id="n11ton12" from="n11" to="n12" priority="-1">
        <lane id="n11ton12_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,111.20 104.20,188.80"/>
        <lane id="n11ton12_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,111.20 101.60,188.80"/>
    </edge>
    <edge id="n11ton21" from="n11" to="n21" priority="-1">
        <lane id="n11ton21_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,95.80 188.80,95.80"/>
        <lane id="n11ton21_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,98.40 188.80,98.40"/>
    </edge>
    <edge id="n12ton02" from="n12" to="n02" priority="-1">
        <lane id="n12ton02_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,204.20 11.20,204.20"/>
        <lane id="n12ton02_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,201.60 11.20,201.60"/>
    </edge>
    <edge id="n12ton11" from="n12" to="n11" priority="-1">
        <lane id="n12ton11_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,188.80 95.80,111.20"/>
        <lane id="n12ton11_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,188.80 98.40,111.20"/>
    </edge>
    <edge id="n12ton13" from="n12" to="n13" priority="-1">
        <lane id="n12ton13_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,211.20 104.20,288.80"/>
        <lane id="n12ton13_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,211.20 101.60,288.80"/>
    </edge>
    <edge id="n12ton22" from="n12" to="n22" priority="-1">
        <lane id="n12ton22_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,195.80 188.80,195.80"/>
        <lane id="n12ton22_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,198.40 188.80,198.40"/>
    </edge>
    <edge id="n13ton03" from="n13" to="n03" priority="-1">
        <lane id="n13ton03_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,304.20 11.20,304.20"/>
        <lane id="n13ton03_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,301.60 11.20,301.60"/>
    </edge>
    <edge id="n13ton12" from="n13" to="n12" priority="-1">
        <lane id="n13ton12_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,288.80 95.80,211.20"/>
        <lane id="n13ton12_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,288.80 98.40,211.20"/>
    </edge>
    <edge id="n13ton14" from="n13" to="n14" priority="-1">
        <lane id="n13ton14_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,311.20 104.20,388.80"/>
        <lane id="n13ton14_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,311.20 101.60,388.80"/>
    </edge>
    <edge id="n13ton23" from="n13" to="n23" priority="-1">
        <lane id="n13ton23_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,295.80 188.80,295.80"/>
        <lane id="n13ton23_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,298.40 188.80,298.40"/>
    </edge>
    <edge id="n14ton04" from="n14" to="n04" priority="-1">
        <lane id="n14ton04_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,404.20 11.20,404.20"/>
        <lane id="n14ton04_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,401.60 11.20,401.60"/>
    </edge>
    <edge id="n14ton13" from="n14" to="n13" priority="-1">
        <lane id="n14ton13_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,388.80 95.80,311.20"/>
        <lane id="n14ton13_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,388.80 98.40,311.20"/>
    </edge>
    <edge id="n14ton15" from="n14" to="n15" priority="-1">
        <lane id="n14ton15_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,411.20 104.20,488.80"/>
        <lane id="n14ton15_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,411.20 101.60,488.80"/>
    </edge>
    <edge id="n14ton24" from="n14" to="n24" priority="-1">
        <lane id="n14ton24_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,395.80 188.80,395.80"/>
        <lane id="n14ton24_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,398.40 188.80,398.40"/>
    </edge>
    <edge id="n15ton04" from="n15" to="n04" priority="-1" shape="100.00,500.00 15.00,500.00 12.07,499.71 9.26,498.86 6.67,497.47 4.39,495.61 2.53,493.33 1.14,490.74 0.29,487.93 0.00,485.00 0.00,400.00">
        <lane id="n15ton04_0" index="0" allow="pedestrian" speed="11.11" length="175.69" width="2.00" shape="88.80,504.20 14.79,504.20 11.25,503.85 7.64,502.76 4.33,500.98 1.40,498.60 -0.98,495.67 -2.76,492.36 -3.85,488.75 -4.20,485.21 -4.20,411.20"/>
        <lane id="n15ton04_1" index="1" disallow="pedestrian" speed="11.11" length="175.69" shape="88.80,501.60 14.92,501.60 11.76,501.29 8.64,500.35 5.78,498.81 3.25,496.75 1.19,494.22 -0.35,491.36 -1.29,488.24 -1.60,485.08 -1.60,411.20"/>
    </edge>
    <edge id="n15ton14" from="n15" to="n14" priority="-1">
        <lane id="n15ton14_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,488.80 95.80,411.20"/>
        <lane id="n15ton14_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,488.80 98.40,411.20"/>
    </edge>
    <edge id="n15ton25" from="n15" to="n25" priority="-1">
        <lane id="n15ton25_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,495.80 188.80,495.80"/>
        <lane id="n15ton25_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,498.40 188.80,498.40"/>
    </edge>
    <edge id="n20ton10" from="n20" to="n10" priority="-1">
        <lane id="n20ton10_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,4.20 111.20,4.20"/>
        <lane id="n20ton10_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,1.60 111.20,1.60"/>
    </edge>
    <edge id="n20ton21" from="n20" to="n21" priority="-1">
        <lane id="n20ton21_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,11.20 204.20,88.80"/>
        <lane id="n20ton21_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,11.20 201.60,88.80"/>
    </edge>
    <edge id="n20ton30" from="n20" to="n30" priority="-1">
        <lane id="n20ton30_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,-4.20 288.80,-4.20"/>
        <lane id="n20ton30_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,-1.60 288.80,-1.60"/>
    </edge>
    <edge id="n21ton11" from="n21" to="n11" priority="-1">
        <lane id="n21ton11_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,104.20 111.20,104.20"/>
        <lane id="n21ton11_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,101.60 111.20,101.60"/>
    </edge>
    <edge id="n21ton20" from="n21" to="n20" priority="-1">
        <lane id="n21ton20_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,88.80 195.80,11.20"/>
        <lane id="n21ton20_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,88.80 198.40,11.20"/>
    </edge>
    <edge id="n21ton22" from="n21" to="n22" priority="-1">
        <lane id="n21ton22_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,111.20 204.20,188.80"/>
        <lane id="n21ton22_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,111.20 201.60,188.80"/>
    </edge>
    <edge id="n21ton31" from="n21" to="n31" priority="-1">
        <lane id="n21ton31_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,95.80 288.80,95.80"/>
        <lane id="n21ton31_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,98.40 288.80,98.40"/>
    </edge>
    <edge id="n22ton12" from="n22" to="n12" priority="-1">
        <lane id="n22ton12_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,204.20 111.20,204.20"/>
        <lane id="n22ton12_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,201.60 111.20,201.60"/>
    </edge>
    <edge id="n22ton21" from="n22" to="n21" priority="-1">
        <lane id="n22ton21_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,188.80 195.80,111.20"/>
        <lane id="n22ton21_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,188.80 198.40,111.20"/>
    </edge>
    <edge id="n22ton23" from="n22" to="n23" priority="-1">
        <lane id="n22ton23_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,211.20 204.20,288.80"/>
        <lane id="n22ton23_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,211.20 201.60,288.80"/>
    </edge>
    <edge id="n22ton32" from="n22" to="n32" priority="-1">
        <lane id="n22ton32_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,195.80 288.80,195.80"/>
        <lane id="n22ton32_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,198.40 288.80,198.40"/>
    </edge>
    <edge id="n23ton13" from="n23" to="n13" priority="-1">
        <lane id="n23ton13_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,304.20 111.20,304.20"/>
        <lane id="n23ton13_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,301.60 111.20,301.60"/>
    </edge>
    <edge id="n23ton22" from="n23" to="n22" priority="-1">
        <lane id="n23ton22_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,288.80 195.80,211.20"/>
        <lane id="n23ton22_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,288.80 198.40,211.20"/>
    </edge>
    <edge id="n23ton24" from="n23" to="n24" priority="-1">
        <lane id="n23ton24_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,311.20 204.20,388.80"/>
        <lane id="n23ton24_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,311.20 201.60,388.80"/>
    </edge>
    <edge id="n23ton33" from="n23" to="n33" priority="-1">
        <lane id="n23ton33_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,295.80 288.80,295.80"/>
        <lane id="n23ton33_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,298.40 288.80,298.40"/>
    </edge>
    <edge id="n24ton14" from="n24" to="n14" priority="-1">
        <lane id="n24ton14_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,404.20 111.20,404.20"/>
        <lane id="n24ton14_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,401.60 111.20,401.60"/>
    </edge>
    <edge id="n24ton23" from="n24" to="n23" priority="-1">
        <lane id="n24ton23_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,388.80 195.80,311.20"/>
        <lane id="n24ton23_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,388.80 198.40,311.20"/>
    </edge>
    <edge id="n24ton25" from="n24" to="n25" priority="-1">
        <lane id="n24ton25_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,411.20 204.20,488.80"/>
        <lane id="n24ton25_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,411.20 201.60,488.80"/>
    </edge>
    <edge id="n24ton34" from="n24" to="n34" priority="-1">
        <lane id="n24ton34_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,395.80 288.80,395.80"/>
        <lane id="n24ton34_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,398.40 288.80,398.40"/>
    </edge>
    <edge id="n25ton15" from="n25" to="n15" priority="-1">
        <lane id="n25ton15_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,504.20 111.20,504.20"/>
        <lane id="n25ton15_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,501.60 111.20,501.60"/>
    </edge>
    <edge id="n25ton24" from="n25" to="n24" priority="-1">
        <lane id="n25ton24_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,488.80 195.80,411.20"/>
        <lane id="n25ton24_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,488.80 198.40,411.20"/>
    </edge>
    <edge id="n25ton35" from="n25" to="n35" priority="-1">
        <lane id="n25ton35_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,495.80 288.80,495.80"/>
        <lane id="n25ton35_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,498.40 288.80,498.40"/>
    </edge>
    <edge id="n30ton20" from="n30" to="n20" priority="-1">
        <lane id="n30ton20_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,4.20 211.20,4.20"/>
        <lane id="n30ton20_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,1.60 211.20,1.60"/>
    </edge>
    <edge id="n30ton31" from="n30" to="n31" priority="-1">
        <lane id="n30ton31_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,11.20 304.20,88.80"/>
        <lane id="n30ton31_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,11.20 301.60,88.80"/>
    </edge>
    <edge id="n30ton40" from="n30" to="n40" priority="-1">
        <lane id="n30ton40_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,-4.20 388.80,-4.20"/>
        <lane id="n30ton40_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,-1.60 388.80,-1.60"/>
    </edge>
    <edge id="n31ton21" from="n31" to="n21" priority="-1">
        <lane id="n31ton21_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,104.20 211.20,104.20"/>
        <lane id="n31ton21_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,101.60 211.20,101.60"/>
    </edge>
    <edge id="n31ton30" from="n31" to="n30" priority="-1">
        <lane id="n31ton30_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,88.80 295.80,11.20"/>
        <lane id="n31ton30_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,88.80 298.40,11.20"/>
    </edge>
    <edge id="n31ton32" from="n31" to="n32" priority="-1">
        <lane id="n31ton32_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,111.20 304.20,188.80"/>
        <lane id="n31ton32_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,111.20 301.60,188.80"/>
    </edge>
    <edge id="n31ton41" from="n31" to="n41" priority="-1">
        <lane id="n31ton41_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,95.80 388.80,95.80"/>
        <lane id="n31ton41_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,98.40 388.80,98.40"/>
    </edge>
    <edge id="n32ton22" from="n32" to="n22" priority="-1">
        <lane id="n32ton22_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,204.20 211.20,204.20"/>
        <lane id="n32ton22_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,201.60 211.20,201.60"/>
    </edge>
    <edge id="n32ton31" from="n32" to="n31" priority="-1">
        <lane id="n32ton31_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,188.80 295.80,111.20"/>
        <lane id="n32ton31_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,188.80 298.40,111.20"/>
    </edge>
    <edge id="n32ton33" from="n32" to="n33" priority="-1">
        <lane id="n32ton33_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,211.20 304.20,288.80"/>
        <lane id="n32ton33_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,211.20 301.60,288.80"/>
    </edge>
    <edge id="n32ton42" from="n32" to="n42" priority="-1">
        <lane id="n32ton42_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,195.80 388.80,195.80"/>
        <lane id="n32ton42_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,198.40 388.80,198.40"/>
    </edge>
    <edge id="n33ton23" from="n33" to="n23" priority="-1">
        <lane id="n33ton23_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,304.20 211.20,304.20"/>
        <lane id="n33ton23_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,301.60 211.20,301.60"/>
    </edge>
    <edge id="n33ton32" from="n33" to="n32" priority="-1">
        <lane id="n33ton32_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,288.80 295.80,211.20"/>
        <lane id="n33ton32_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,288.80 298.40,211.20"/>
    </edge>
    <edge id="n33ton34" from="n33" to="n34" priority="-1">
        <lane id="n33ton34_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,311.20 304.20,388.80"/>
        <lane id="n33ton34_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,311.20 301.60,388.80"/>
    </edge>
    <edge id="n33ton43" from="n33" to="n43" priority="-1">
        <lane id="n33ton43_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,295.80 388.80,295.80"/>
        <lane id="n33ton43_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,298.40 388.80,298.40"/>
    </edge>
    <edge id="n34ton24" from="n34" to="n24" priority="-1">
        <lane id="n34ton24_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,404.20 211.20,404.20"/>
        <lane id="n34ton24_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,401.60 211.20,401.60"/>
    </edge>
    <edge id="n34ton33" from="n34" to="n33" priority="-1">
        <lane id="n34ton33_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,388.80 295.80,311.20"/>
        <lane id="n34ton33_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,388.80 298.40,311.20"/>
    </edge>
    <edge id="n34ton35" from="n34" to="n35" priority="-1">
        <lane id="n34ton35_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,411.20 304.20,488.80"/>
        <lane id="n34ton35_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,411.20 301.60,488.80"/>
    </edge>
    <edge id="n34ton44" from="n34" to="n44" priority="-1">
        <lane id="n34ton44_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,395.80 388.80,395.80"/>
        <lane id="n34ton44_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,398.40 388.80,398.40"/>
    </edge>
    <edge id="n35ton25" from="n35" to="n25" priority="-1">
        <lane id="n35ton25_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,504.20 211.20,504.20"/>
        <lane id="n35ton25_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,501.60 211.20,501.60"/>
    </edge>
    <edge id="n35ton34" from="n35" to="n34" priority="-1">
        <lane id="n35ton34_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,488.80 295.80,411.20"/>
        <lane id="n35ton34_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,488.80 298.40,411.20"/>
    </edge>
    <edge id="n35ton45" from="n35" to="n45" priority="-1">
        <lane id="n35ton45_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,495.80 388.80,495.80"/>
        <lane id="n35ton45_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,498.40 388.80,498.40"/>
    </edge>
    <edge id="n40ton30" from="n40" to="n30" priority="-1">
        <lane id="n40ton30_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,4.20 311.20,4.20"/>
        <lane id="n40ton30_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,1.60 311.20,1.60"/>
    </edge>
    <edge id="n40ton41" from="n40" to="n41" priority="-1">
        <lane id="n40ton41_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,11.20 404.20,88.80"/>
        <lane id="n40ton41_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,11.20 401.60,88.80"/>
    </edge>
    <edge id="n40ton51" from="n40" to="n51" priority="-1" shape="400.00,0.00 485.00,0.00 487.93,0.29 490.74,1.14 493.33,2.53 495.61,4.39 497.47,6.67 498.86,9.26 499.71,12.07 500.00,15.00 500.00,100.00">
        <lane id="n40ton51_0" index="0" allow="pedestrian" speed="11.11" length="175.69" width="2.00" shape="411.20,-4.20 485.21,-4.20 488.75,-3.85 492.36,-2.76 495.67,-0.98 498.60,1.40 500.98,4.33 502.76,7.64 503.85,11.25 504.20,14.79 504.20,88.80"/>
        <lane id="n40ton51_1" index="1" disallow="pedestrian" speed="11.11" length="175.69" shape="411.20,-1.60 485.08,-1.60 488.24,-1.29 491.36,-0.35 494.22,1.19 496.75,3.25 498.81,5.78 500.35,8.64 501.29,11.76 501.60,14.92 501.60,88.80"/>
    </edge>
    <edge id="n41ton31" from="n41" to="n31" priority="-1">
        <lane id="n41ton31_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,104.20 311.20,104.20"/>
        <lane id="n41ton31_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,101.60 311.20,101.60"/>
    </edge>
    <edge id="n41ton40" from="n41" to="n40" priority="-1">
        <lane id="n41ton40_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,88.80 395.80,11.20"/>
        <lane id="n41ton40_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,88.80 398.40,11.20"/>
    </edge>
    <edge id="n41ton42" from="n41" to="n42" priority="-1">
        <lane id="n41ton42_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,111.20 404.20,188.80"/>
        <lane id="n41ton42_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,111.20 401.60,188.80"/>
    </edge>
    <edge id="n41ton51" from="n41" to="n51" priority="-1">
        <lane id="n41ton51_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="411.20,95.80 488.80,95.80"/>
        <lane id="n41ton51_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="411.20,98.40 488.80,98.40"/>
    </edge>
    <edge id="n42ton32" from="n42" to="n32" priority="-1">
        <lane id="n42ton32_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,204.20 311.20,204.20"/>
        <lane id="n42ton32_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,201.60 311.20,201.60"/>
    </edge>
    <edge id="n42ton41" from="n42" to="n41" priority="-1">
        <lane id="n42ton41_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,188.80 395.80,111.20"/>
        <lane id="n42ton41_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,188.80 398.40,111.20"/>
    </edge>
    <edge id="n42ton43" from="n42" to="n43" priority="-1">
        <lane id="n42ton43_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,211.20 404.20,288.80"/>
        <lane id="n42ton43_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,211.20 401.60,288.80"/>
    </edge>
    <edge id="n42ton52" from="n42" to="n52" priority="-1">
        <lane id="n42ton52_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="411.20,195.80 488.80,195.80"/>
        <lane id="n42ton52_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="411.20,198.40 488.80,198.40"/>
    </edge>
    <edge id="n43ton33" from="n43" to="n33" priority="-1">
        <lane id="n43ton33_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,304.20 311.20,304.20"/>
        <lane id="n43ton33_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,301.60 311.20,301.60"/>
    </edge>
    <edge id="n43ton42" from="n43" to="n42" priority="-1">
        <lane id="n43ton42_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,288.80 395.80,211.20"/>
        <lane id="n43ton42_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,288.80 398.40,211.20"/>
    </edge>
    <edge id="n43ton44" from="n43" to="n44" priority="-1">
        <lane id="n43ton44_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,311.20 404.20,388.80"/>
        <lane id="n43ton44_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,311.20 401.60,388.80"/>
    </edge>
    <edge id="n43ton53" from="n43" to="n53" priority="-1">
        <lane id="n43ton53_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="411.20,295.80 488.80,295.80"/>
        <lane id="n43ton53_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="411.20,298.40 488.80,298.40"/>
    </edge>
    <edge id="n44ton34" from="n44" to="n34" priority="-1">
        <lane id="n44ton34_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,404.20 311.20,404.20"/>
        <lane id="n44ton34_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,401.60 311.20,401.60"/>
    </edge>
    <edge id="n44ton43" from="n44" to="n43" priority="-1">
        <lane id="n44ton43_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,388.80 395.80,311.20"/>
        <lane id="n44ton43_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,388.80 398.40,311.20"/>
    </edge>
    <edge id="n44ton45" from="n44" to="n45" priority="-1">
        <lane id="n44ton45_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,411.20 404.20,488.80"/>
        <lane id="n44ton45_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,411.20 401.60,488.80"/>
    </edge>
    <edge id="n44ton54" from="n44" to="n54" priority="-1">
        <lane id="n44ton54_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="411.20,395.80 488.80,395.80"/>
        <lane id="n44ton54_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="411.20,398.40 488.80,398.40"/>
    </edge>
    <edge id="n45ton35" from="n45" to="n35" priority="-1">
        <lane id="n45ton35_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,504.20 311.20,504.20"/>
        <lane id="n45ton35_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,501.60 311.20,501.60"/>
    </edge>
    <edge id="n45ton44" from="n45" to="n44" priority="-1">
        <lane id="n45ton44_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,488.80 395.80,411.20"/>
        <lane id="n45ton44_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,488.80 398.40,411.20"/>
    </edge>
    <edge id="n45ton54" from="n45" to="n54" priority="-1" shape="400.00,500.00 485.00,500.00 487.93,499.71 490.74,498.86 493.33,497.47 495.61,495.61 497.47,493.33 498.86,490.74 499.71,487.93 500.00,485.00 500.00,400.00">
        <lane id="n45ton54_0" index="0" allow="pedestrian" speed="11.11" length="166.56" width="2.00" shape="411.20,495.80 484.79,495.80 487.11,495.57 489.12,494.96 490.99,493.96 492.62,492.62 493.96,490.99 494.96,489.12 495.57,487.11 495.80,484.79 495.80,411.20"/>
        <lane id="n45ton54_1" index="1" disallow="pedestrian" speed="11.11" length="166.56" shape="411.20,498.40 484.92,498.40 487.62,498.13 490.12,497.37 492.44,496.13 494.47,494.47 496.13,492.44 497.37,490.12 498.13,487.62 498.40,484.92 498.40,411.20"/>
    </edge>
    <edge id="n51ton40" from="n51" to="n40" priority="-1" shape="500.00,100.00 500.00,15.00 499.71,12.07 498.86,9.26 497.47,6.67 495.61,4.39 493.33,2.53 490.74,1.14 487.93,0.29 485.00,0.00 400.00,0.00">
        <lane id="n51ton40_0" index="0" allow="pedestrian" speed="11.11" length="166.56" width="2.00" shape="495.80,88.80 495.80,15.21 495.57,12.89 494.96,10.88 493.96,9.01 492.62,7.38 490.99,6.04 489.12,5.04 487.11,4.43 484.79,4.20 411.20,4.20"/>
        <lane id="n51ton40_1" index="1" disallow="pedestrian" speed="11.11" length="166.56" shape="498.40,88.80 498.40,15.08 498.13,12.38 497.37,9.88 496.13,7.56 494.47,5.53 492.44,3.87 490.12,2.63 487.62,1.87 484.92,1.60 411.20,1.60"/>
    </edge>
    <edge id="n51ton41" from="n51" to="n41" priority="-1">
        <lane id="n51ton41_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="488.80,104.20 411.20,104.20"/>
        <lane id="n51ton41_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="488.80,101.60 411.20,101.60"/>
    </edge>
    <edge id="n51ton52" from="n51" to="n52" priority="-1">
        <lane id="n51ton52_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="504.20,111.20 504.20,188.80"/>
        <lane id="n51ton52_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="501.60,111.20 501.60,188.80"/>
    </edge>
    <edge id="n52ton42" from="n52" to="n42" priority="-1">
        <lane id="n52ton42_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="488.80,204.20 411.20,204.20"/>
        <lane id="n52ton42_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="488.80,201.60 411.20,201.60"/>
    </edge>
    <edge id="n52ton51" from="n52" to="n51" priority="-1">
        <lane id="n52ton51_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="495.80,188.80 495.80,111.20"/>
        <lane id="n52ton51_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="498.40,188.80 498.40,111.20"/>
    </edge>
    <edge id="n52ton53" from="n52" to="n53" priority="-1">
        <lane id="n52ton53_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="504.20,211.20 504.20,288.80"/>
        <lane id="n52ton53_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="501.60,211.20 501.60,288.80"/>
    </edge>
    <edge id="n53ton43" from="n53" to="n43" priority="-1">
        <lane id="n53ton43_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="488.80,304.20 411.20,304.20"/>
        <lane id="n53ton43_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="488.80,301.60 411.20,301.60"/>
    </edge>
    <edge id="n53ton52" from="n53" to="n52" priority="-1">
        <lane id="n53ton52_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="495.80,288.80 495.80,211.20"/>
        <lane id="n53ton52_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="498.40,288.80 498.40,211.20"/>
    </edge>
    <edge id="n53ton54" from="n53" to="n54" priority="-1">
        <lane id="n53ton54_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="504.20,311.20 504.20,388.80"/>
        <lane id="n53ton54_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="501.60,311.20 501.60,388.80"/>
    </edge>
    <edge id="n54ton44" from="n54" to="n44" priority="-1">
        <lane id="n54ton44_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="488.80,404.20 411.20,404.20"/>
        <lane id="n54ton44_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="488.80,401.60 411.20,401.60"/>
    </edge>
    <edge id="n54ton45" from="n54" to="n45" priority="-1" shape="500.00,400.00 500.00,485.00 499.71,487.93 498.86,490.74 497.47,493.33 495.61,495.61 493.33,497.47 490.74,498.86 487.93,499.71 485.00,500.00 400.00,500.00">
        <lane id="n54ton45_0" index="0" allow="pedestrian" speed="11.11" length="175.69" width="2.00" shape="504.20,411.20 504.20,485.21 503.85,488.75 502.76,492.36 500.98,495.67 498.60,498.60 495.67,500.98 492.36,502.76 488.75,503.85 485.21,504.20 411.20,504.20"/>
        <lane id="n54ton45_1" index="1" disallow="pedestrian" speed="11.11" length="175.69" shape="501.60,411.20 501.60,485.08 501.29,488.24 500.35,491.36 498.81,494.22 496.75,496.75 494.22,498.81 491.36,500.35 488.24,501.29 485.08,501.60 411.20,501.60"/>
    </edge>
    <edge id="n54ton53" from="n54" to="n53" priority="-1">
        <lane id="n54ton53_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="495.80,388.80 495.80,311.20"/>
        <lane id="n54ton53_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="498.40,388.80 498.40,311.20"/>
    </edge>

    <tlLogic id="n01" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n02" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n03" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n04" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n10" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n11" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n12" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n13" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n14" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n15" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n20" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n21" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n23" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n24" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n25" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n30" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n31" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n32" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n33" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n34" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n35" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n40" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n41" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n42" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n43" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n44" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n45" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n51" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="n52" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="n53" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="n54" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="n01" type="traffic_light" x="0.00" y="100.00" incLanes="n02ton01_0 n02ton01_1 n11ton01_0 n11ton01_1 n10ton01_0 n10ton01_1 :n01_w1_0 :n01_w2_0 :n01_w0_0" intLanes=":n01_0_0 :n01_6_0 :n01_7_0 :n01_8_0 :n01_9_0 :n01_5_0 :n01_c0_0 :n01_c1_0 :n01_c2_0" shape="-5.20,111.20 5.20,111.20 5.87,107.87 6.70,106.70 7.87,105.87 9.37,105.37 11.20,105.20 11.20,94.80 7.87,94.13 6.70,93.30 5.87,92.13 5.37,90.63 5.20,88.80 -5.20,88.80" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n02" type="traffic_light" x="0.00" y="200.00" incLanes="n03ton02_0 n03ton02_1 n12ton02_0 n12ton02_1 n01ton02_0 n01ton02_1 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_6_0 :n02_7_0 :n02_8_0 :n02_9_0 :n02_5_0 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-5.20,211.20 5.20,211.20 5.87,207.87 6.70,206.70 7.87,205.87 9.37,205.37 11.20,205.20 11.20,194.80 7.87,194.13 6.70,193.30 5.87,192.13 5.37,190.63 5.20,188.80 -5.20,188.80" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n03" type="traffic_light" x="0.00" y="300.00" incLanes="n04ton03_0 n04ton03_1 n13ton03_0 n13ton03_1 n02ton03_0 n02ton03_1 :n03_w1_0 :n03_w2_0 :n03_w0_0" intLanes=":n03_0_0 :n03_6_0 :n03_7_0 :n03_8_0 :n03_9_0 :n03_5_0 :n03_c0_0 :n03_c1_0 :n03_c2_0" shape="-5.20,311.20 5.20,311.20 5.87,307.87 6.70,306.70 7.87,305.87 9.37,305.37 11.20,305.20 11.20,294.80 7.87,294.13 6.70,293.30 5.87,292.13 5.37,290.63 5.20,288.80 -5.20,288.80" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n04" type="traffic_light" x="0.00" y="400.00" incLanes="n15ton04_0 n15ton04_1 n14ton04_0 n14ton04_1 n03ton04_0 n03ton04_1 :n04_w1_0 :n04_w2_0 :n04_w0_0" intLanes=":n04_0_0 :n04_6_0 :n04_7_0 :n04_8_0 :n04_9_0 :n04_5_0 :n04_c0_0 :n04_c1_0 :n04_c2_0" shape="-5.20,411.20 5.20,411.20 5.87,407.87 6.70,406.70 7.87,405.87 9.37,405.37 11.20,405.20 11.20,394.80 7.87,394.13 6.70,393.30 5.87,392.13 5.37,390.63 5.20,388.80 -5.20,388.80" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n10" type="traffic_light" x="100.00" y="0.00" incLanes="n11ton10_0 n11ton10_1 n20ton10_0 n20ton10_1 n01ton10_0 n01ton10_1 :n10_w1_0 :n10_w2_0 :n10_w0_0" intLanes=":n10_6_0 :n10_7_0 :n10_8_0 :n10_3_0 :n10_4_0 :n10_9_0 :n10_c0_0 :n10_c1_0 :n10_c2_0" shape="94.80,11.20 105.20,11.20 105.87,7.87 106.70,6.70 107.87,5.87 109.37,5.37 111.20,5.20 111.20,-5.20 88.80,-5.20 88.80,5.20 92.13,5.87 93.30,6.70 94.13,7.87 94.63,9.37" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n11" type="traffic_light" x="100.00" y="100.00" incLanes="n12ton11_0 n12ton11_1 n21ton11_0 n21ton11_1 n10ton11_0 n10ton11_1 n01ton11_0 n01ton11_1 :n11_w1_0 :n11_w2_0 :n11_w3_0 :n11_w0_0" intLanes=":n11_12_0 :n11_1_0 :n11_13_0 :n11_14_0 :n11_4_0 :n11_15_0 :n11_16_0 :n11_7_0 :n11_17_0 :n11_18_0 :n11_10_0 :n11_19_0 :n11_c0_0 :n11_c1_0 :n11_c2_0 :n11_c3_0" shape="94.80,111.20 105.20,111.20 105.87,107.87 106.70,106.70 107.87,105.87 109.37,105.37 111.20,105.20 111.20,94.80 107.87,94.13 106.70,93.30 105.87,92.13 105.37,90.63 105.20,88.80 94.80,88.80 94.13,92.13 93.30,93.30 92.13,94.13 90.63,94.63 88.80,94.80 88.80,105.20 92.13,105.87 93.30,106.70 94.13,107.87 94.63,109.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n12" type="traffic_light" x="100.00" y="200.00" incLanes="n13ton12_0 n13ton12_1 n22ton12_0 n22ton12_1 n11ton12_0 n11ton12_1 n02ton12_0 n02ton12_1 :n12_w1_0 :n12_w2_0 :n12_w3_0 :n12_w0_0" intLanes=":n12_12_0 :n12_1_0 :n12_13_0 :n12_14_0 :n12_4_0 :n12_15_0 :n12_16_0 :n12_7_0 :n12_17_0 :n12_18_0 :n12_10_0 :n12_19_0 :n12_c0_0 :n12_c1_0 :n12_c2_0 :n12_c3_0" shape="94.80,211.20 105.20,211.20 105.87,207.87 106.70,206.70 107.87,205.87 109.37,205.37 111.20,205.20 111.20,194.80 107.87,194.13 106.70,193.30 105.87,192.13 105.37,190.63 105.20,188.80 94.80,188.80 94.13,192.13 93.30,193.30 92.13,194.13 90.63,194.63 88.80,194.80 88.80,205.20 92.13,205.87 93.30,206.70 94.13,207.87 94.63,209.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n13" type="traffic_light" x="100.00" y="300.00" incLanes="n14ton13_0 n14ton13_1 n23ton13_0 n23ton13_1 n12ton13_0 n12ton13_1 n03ton13_0 n03ton13_1 :n13_w1_0 :n13_w2_0 :n13_w3_0 :n13_w0_0" intLanes=":n13_12_0 :n13_1_0 :n13_13_0 :n13_14_0 :n13_4_0 :n13_15_0 :n13_16_0 :n13_7_0 :n13_17_0 :n13_18_0 :n13_10_0 :n13_19_0 :n13_c0_0 :n13_c1_0 :n13_c2_0 :n13_c3_0" shape="94.80,311.20 105.20,311.20 105.87,307.87 106.70,306.70 107.87,305.87 109.37,305.37 111.20,305.20 111.20,294.80 107.87,294.13 106.70,293.30 105.87,292.13 105.37,290.63 105.20,288.80 94.80,288.80 94.13,292.13 93.30,293.30 92.13,294.13 90.63,294.63 88.80,294.80 88.80,305.20 92.13,305.87 93.30,306.70 94.13,307.87 94.63,309.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n14" type="traffic_light" x="100.00" y="400.00" incLanes="n15ton14_0 n15ton14_1 n24ton14_0 n24ton14_1 n13ton14_0 n13ton14_1 n04ton14_0 n04ton14_1 :n14_w1_0 :n14_w2_0 :n14_w3_0 :n14_w0_0" intLanes=":n14_12_0 :n14_1_0 :n14_13_0 :n14_14_0 :n14_4_0 :n14_15_0 :n14_16_0 :n14_7_0 :n14_17_0 :n14_18_0 :n14_10_0 :n14_19_0 :n14_c0_0 :n14_c1_0 :n14_c2_0 :n14_c3_0" shape="94.80,411.20 105.20,411.20 105.87,407.87 106.70,406.70 107.87,405.87 109.37,405.37 111.20,405.20 111.20,394.80 107.87,394.13 106.70,393.30 105.87,392.13 105.37,390.63 105.20,388.80 94.80,388.80 94.13,392.13 93.30,393.30 92.13,394.13 90.63,394.63 88.80,394.80 88.80,405.20 92.13,405.87 93.30,406.70 94.13,407.87 94.63,409.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n15" type="traffic_light" x="100.00" y="500.00" incLanes="n25ton15_0 n25ton15_1 n14ton15_0 n14ton15_1 n04ton15_0 n04ton15_1 :n15_w1_0 :n15_w2_0 :n15_w0_0" intLanes=":n15_0_0 :n15_6_0 :n15_7_0 :n15_8_0 :n15_9_0 :n15_5_0 :n15_c0_0 :n15_c1_0 :n15_c2_0" shape="111.20,505.20 111.20,494.80 107.87,494.13 106.70,493.30 105.87,492.13 105.37,490.63 105.20,488.80 94.80,488.80 94.13,492.13 93.30,493.30 92.13,494.13 90.63,494.63 88.80,494.80 88.80,505.20" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n20" type="traffic_light" x="200.00" y="0.00" incLanes="n21ton20_0 n21ton20_1 n30ton20_0 n30ton20_1 n10ton20_0 n10ton20_1 :n20_w1_0 :n20_w2_0 :n20_w0_0" intLanes=":n20_6_0 :n20_7_0 :n20_8_0 :n20_3_0 :n20_4_0 :n20_9_0 :n20_c0_0 :n20_c1_0 :n20_c2_0" shape="194.80,11.20 205.20,11.20 205.87,7.87 206.70,6.70 207.87,5.87 209.37,5.37 211.20,5.20 211.20,-5.20 188.80,-5.20 188.80,5.20 192.13,5.87 193.30,6.70 194.13,7.87 194.63,9.37" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n21" type="traffic_light" x="200.00" y="100.00" incLanes="n22ton21_0 n22ton21_1 n31ton21_0 n31ton21_1 n20ton21_0 n20ton21_1 n11ton21_0 n11ton21_1 :n21_w1_0 :n21_w2_0 :n21_w3_0 :n21_w0_0" intLanes=":n21_12_0 :n21_1_0 :n21_13_0 :n21_14_0 :n21_4_0 :n21_15_0 :n21_16_0 :n21_7_0 :n21_17_0 :n21_18_0 :n21_10_0 :n21_19_0 :n21_c0_0 :n21_c1_0 :n21_c2_0 :n21_c3_0" shape="194.80,111.20 205.20,111.20 205.87,107.87 206.70,106.70 207.87,105.87 209.37,105.37 211.20,105.20 211.20,94.80 207.87,94.13 206.70,93.30 205.87,92.13 205.37,90.63 205.20,88.80 194.80,88.80 194.13,92.13 193.30,93.30 192.13,94.13 190.63,94.63 188.80,94.80 188.80,105.20 192.13,105.87 193.30,106.70 194.13,107.87 194.63,109.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n22" type="traffic_light" x="200.00" y="200.00" incLanes="n23ton22_0 n23ton22_1 n32ton22_0 n32ton22_1 n21ton22_0 n21ton22_1 n12ton22_0 n12ton22_1 :n22_w1_0 :n22_w2_0 :n22_w3_0 :n22_w0_0" intLanes=":n22_12_0 :n22_1_0 :n22_13_0 :n22_14_0 :n22_4_0 :n22_15_0 :n22_16_0 :n22_7_0 :n22_17_0 :n22_18_0 :n22_10_0 :n22_19_0 :n22_c0_0 :n22_c1_0 :n22_c2_0 :n22_c3_0" shape="194.80,211.20 205.20,211.20 205.87,207.87 206.70,206.70 207.87,205.87 209.37,205.37 211.20,205.20 211.20,194.80 207.87,194.13 206.70,193.30 205.87,192.13 205.37,190.63 205.20,188.80 194.80,188.80 194.13,192.13 193.30,193.30 192.13,194.13 190.63,194.63 188.80,194.80 188.80,205.20 192.13,205.87 193.30,206.70 194.13,207.87 194.63,209.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n23" type="traffic_light" x="200.00" y="300.00" incLanes="n24ton23_0 n24ton23_1 n33ton23_0 n33ton23_1 n22ton23_0 n22ton23_1 n13ton23_0 n13ton23_1 :n23_w1_0 :n23_w2_0 :n23_w3_0 :n23_w0_0" intLanes=":n23_12_0 :n23_1_0 :n23_13_0 :n23_14_0 :n23_4_0 :n23_15_0 :n23_16_0 :n23_7_0 :n23_17_0 :n23_18_0 :n23_10_0 :n23_19_0 :n23_c0_0 :n23_c1_0 :n23_c2_0 :n23_c3_0" shape="194.80,311.20 205.20,311.20 205.87,307.87 206.70,306.70 207.87,305.87 209.37,305.37 211.20,305.20 211.20,294.80 207.87,294.13 206.70,293.30 205.87,292.13 205.37,290.63 205.20,288.80 194.80,288.80 194.13,292.13 193.30,293.30 192.13,294.13 190.63,294.63 188.80,294.80 188.80,305.20 192.13,305.87 193.30,306.70 194.13,307.87 194.63,309.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n24" type="traffic_light" x="200.00" y="400.00" incLanes="n25ton24_0 n25ton24_1 n34ton24_0 n34ton24_1 n23ton24_0 n23ton24_1 n14ton24_0 n14ton24_1 :n24_w1_0 :n24_w2_0 :n24_w3_0 :n24_w0_0" intLanes=":n24_12_0 :n24_1_0 :n24_13_0 :n24_14_0 :n24_4_0 :n24_15_0 :n24_16_0 :n24_7_0 :n24_17_0 :n24_18_0 :n24_10_0 :n24_19_0 :n24_c0_0 :n24_c1_0 :n24_c2_0 :n24_c3_0" shape="194.80,411.20 205.20,411.20 205.87,407.87 206.70,406.70 207.87,405.87 209.37,405.37 211.20,405.20 211.20,394.80 207.87,394.13 206.70,393.30 205.87,392.13 205.37,390.63 205.20,388.80 194.80,388.80 194.13,392.13 193.30,393.30 192.13,394.13 190.63,394.63 188.80,394.80 188.80,405.20 192.13,405.87 193.30,406.70 194.13,407.87 194.63,409.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n25" type="traffic_light" x="200.00" y="500.00" incLanes="n35ton25_0 n35ton25_1 n24ton25_0 n24ton25_1 n15ton25_0 n15ton25_1 :n25_w1_0 :n25_w2_0 :n25_w0_0" intLanes=":n25_0_0 :n25_6_0 :n25_7_0 :n25_8_0 :n25_9_0 :n25_5_0 :n25_c0_0 :n25_c1_0 :n25_c2_0" shape="211.20,505.20 211.20,494.80 207.87,494.13 206.70,493.30 205.87,492.13 205.37,490.63 205.20,488.80 194.80,488.80 194.13,492.13 193.30,493.30 192.13,494.13 190.63,494.63 188.80,494.80 188.80,505.20" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n30" type="traffic_light" x="300.00" y="0.00" incLanes="n31ton30_0 n31ton30_1 n40ton30_0 n40ton30_1 n20ton30_0 n20ton30_1 :n30_w1_0 :n30_w2_0 :n30_w0_0" intLanes=":n30_6_0 :n30_7_0 :n30_8_0 :n30_3_0 :n30_4_0 :n30_9_0 :n30_c0_0 :n30_c1_0 :n30_c2_0" shape="294.80,11.20 305.20,11.20 305.87,7.87 306.70,6.70 307.87,5.87 309.37,5.37 311.20,5.20 311.20,-5.20 288.80,-5.20 288.80,5.20 292.13,5.87 293.30,6.70 294.13,7.87 294.63,9.37" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n31" type="traffic_light" x="300.00" y="100.00" incLanes="n32ton31_0 n32ton31_1 n41ton31_0 n41ton31_1 n30ton31_0 n30ton31_1 n21ton31_0 n21ton31_1 :n31_w1_0 :n31_w2_0 :n31_w3_0 :n31_w0_0" intLanes=":n31_12_0 :n31_1_0 :n31_13_0 :n31_14_0 :n31_4_0 :n31_15_0 :n31_16_0 :n31_7_0 :n31_17_0 :n31_18_0 :n31_10_0 :n31_19_0 :n31_c0_0 :n31_c1_0 :n31_c2_0 :n31_c3_0" shape="294.80,111.20 305.20,111.20 305.87,107.87 306.70,106.70 307.87,105.87 309.37,105.37 311.20,105.20 311.20,94.80 307.87,94.13 306.70,93.30 305.87,92.13 305.37,90.63 305.20,88.80 294.80,88.80 294.13,92.13 293.30,93.30 292.13,94.13 290.63,94.63 288.80,94.80 288.80,105.20 292.13,105.87 293.30,106.70 294.13,107.87 294.63,109.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n32" type="traffic_light" x="300.00" y="200.00" incLanes="n33ton32_0 n33ton32_1 n42ton32_0 n42ton32_1 n31ton32_0 n31ton32_1 n22ton32_0 n22ton32_1 :n32_w1_0 :n32_w2_0 :n32_w3_0 :n32_w0_0" intLanes=":n32_12_0 :n32_1_0 :n32_13_0 :n32_14_0 :n32_4_0 :n32_15_0 :n32_16_0 :n32_7_0 :n32_17_0 :n32_18_0 :n32_10_0 :n32_19_0 :n32_c0_0 :n32_c1_0 :n32_c2_0 :n32_c3_0" shape="294.80,211.20 305.20,211.20 305.87,207.87 306.70,206.70 307.87,205.87 309.37,205.37 311.20,205.20 311.20,194.80 307.87,194.13 306.70,193.30 305.87,192.13 305.37,190.63 305.20,188.80 294.80,188.80 294.13,192.13 293.30,193.30 292.13,194.13 290.63,194.63 288.80,194.80 288.80,205.20 292.13,205.87 293.30,206.70 294.13,207.87 294.63,209.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n33" type="traffic_light" x="300.00" y="300.00" incLanes="n34ton33_0 n34ton33_1 n43ton33_0 n43ton33_1 n32ton33_0 n32ton33_1 n23ton33_0 n23ton33_1 :n33_w1_0 :n33_w2_0 :n33_w3_0 :n33_w0_0" intLanes=":n33_12_0 :n33_1_0 :n33_13_0 :n33_14_0 :n33_4_0 :n33_15_0 :n33_16_0 :n33_7_0 :n33_17_0 :n33_18_0 :n33_10_0 :n33_19_0 :n33_c0_0 :n33_c1_0 :n33_c2_0 :n33_c3_0" shape="294.80,311.20 305.20,311.20 305.87,307.87 306.70,306.70 307.87,305.87 309.37,305.37 311.20,305.20 311.20,294.80 307.87,294.13 306.70,293.30 305.87,292.13 305.37,290.63 305.20,288.80 294.80,288.80 294.13,292.13 293.30,293.30 292.13,294.13 290.63,294.63 288.80,294.80 288.80,305.20 292.13,305.87 293.30,306.70 294.13,307.87 294.63,309.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n34" type="traffic_light" x="300.00" y="400.00" incLanes="n35ton34_0 n35ton34_1 n44ton34_0 n44ton34_1 n33ton34_0 n33ton34_1 n24ton34_0 n24ton34_1 :n34_w1_0 :n34_w2_0 :n34_w3_0 :n34_w0_0" intLanes=":n34_12_0 :n34_1_0 :n34_13_0 :n34_14_0 :n34_4_0 :n34_15_0 :n34_16_0 :n34_7_0 :n34_17_0 :n34_18_0 :n34_10_0 :n34_19_0 :n34_c0_0 :n34_c1_0 :n34_c2_0 :n34_c3_0" shape="294.80,411.20 305.20,411.20 305.87,407.87 306.70,406.70 307.87,405.87 309.37,405.37 311.20,405.20 311.20,394.80 307.87,394.13 306.70,393.30 305.87,392.13 305.37,390.63 305.20,388.80 294.80,388.80 294.13,392.13 293.30,393.30 292.13,394.13 290.63,394.63 288.80,394.80 288.80,405.20 292.13,405.87 293.30,406.70 294.13,407.87 294.63,409.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n35" type="traffic_light" x="300.00" y="500.00" incLanes="n45ton35_0 n45ton35_1 n34ton35_0 n34ton35_1 n25ton35_0 n25ton35_1 :n35_w1_0 :n35_w2_0 :n35_w0_0" intLanes=":n35_0_0 :n35_6_0 :n35_7_0 :n35_8_0 :n35_9_0 :n35_5_0 :n35_c0_0 :n35_c1_0 :n35_c2_0" shape="311.20,505.20 311.20,494.80 307.87,494.13 306.70,493.30 305.87,492.13 305.37,490.63 305.20,488.80 294.80,488.80 294.13,492.13 293.30,493.30 292.13,494.13 290.63,494.63 288.80,494.80 288.80,505.20" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n40" type="traffic_light" x="400.00" y="0.00" incLanes="n41ton40_0 n41ton40_1 n51ton40_0 n51ton40_1 n30ton40_0 n30ton40_1 :n40_w1_0 :n40_w2_0 :n40_w0_0" intLanes=":n40_6_0 :n40_7_0 :n40_8_0 :n40_3_0 :n40_4_0 :n40_9_0 :n40_c0_0 :n40_c1_0 :n40_c2_0" shape="394.80,11.20 405.20,11.20 405.87,7.87 406.70,6.70 407.87,5.87 409.37,5.37 411.20,5.20 411.20,-5.20 388.80,-5.20 388.80,5.20 392.13,5.87 393.30,6.70 394.13,7.87 394.63,9.37" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n41" type="traffic_light" x="400.00" y="100.00" incLanes="n42ton41_0 n42ton41_1 n51ton41_0 n51ton41_1 n40ton41_0 n40ton41_1 n31ton41_0 n31ton41_1 :n41_w1_0 :n41_w2_0 :n41_w3_0 :n41_w0_0" intLanes=":n41_12_0 :n41_1_0 :n41_13_0 :n41_14_0 :n41_4_0 :n41_15_0 :n41_16_0 :n41_7_0 :n41_17_0 :n41_18_0 :n41_10_0 :n41_19_0 :n41_c0_0 :n41_c1_0 :n41_c2_0 :n41_c3_0" shape="394.80,111.20 405.20,111.20 405.87,107.87 406.70,106.70 407.87,105.87 409.37,105.37 411.20,105.20 411.20,94.80 407.87,94.13 406.70,93.30 405.87,92.13 405.37,90.63 405.20,88.80 394.80,88.80 394.13,92.13 393.30,93.30 392.13,94.13 390.63,94.63 388.80,94.80 388.80,105.20 392.13,105.87 393.30,106.70 394.13,107.87 394.63,109.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n42" type="traffic_light" x="400.00" y="200.00" incLanes="n43ton42_0 n43ton42_1 n52ton42_0 n52ton42_1 n41ton42_0 n41ton42_1 n32ton42_0 n32ton42_1 :n42_w1_0 :n42_w2_0 :n42_w3_0 :n42_w0_0" intLanes=":n42_12_0 :n42_1_0 :n42_13_0 :n42_14_0 :n42_4_0 :n42_15_0 :n42_16_0 :n42_7_0 :n42_17_0 :n42_18_0 :n42_10_0 :n42_19_0 :n42_c0_0 :n42_c1_0 :n42_c2_0 :n42_c3_0" shape="394.80,211.20 405.20,211.20 405.87,207.87 406.70,206.70 407.87,205.87 409.37,205.37 411.20,205.20 411.20,194.80 407.87,194.13 406.70,193.30 405.87,192.13 405.37,190.63 405.20,188.80 394.80,188.80 394.13,192.13 393.30,193.30 392.13,194.13 390.63,194.63 388.80,194.80 388.80,205.20 392.13,205.87 393.30,206.70 394.13,207.87 394.63,209.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n43" type="traffic_light" x="400.00" y="300.00" incLanes="n44ton43_0 n44ton43_1 n53ton43_0 n53ton43_1 n42ton43_0 n42ton43_1 n33ton43_0 n33ton43_1 :n43_w1_0 :n43_w2_0 :n43_w3_0 :n43_w0_0" intLanes=":n43_12_0 :n43_1_0 :n43_13_0 :n43_14_0 :n43_4_0 :n43_15_0 :n43_16_0 :n43_7_0 :n43_17_0 :n43_18_0 :n43_10_0 :n43_19_0 :n43_c0_0 :n43_c1_0 :n43_c2_0 :n43_c3_0" shape="394.80,311.20 405.20,311.20 405.87,307.87 406.70,306.70 407.87,305.87 409.37,305.37 411.20,305.20 411.20,294.80 407.87,294.13 406.70,293.30 405.87,292.13 405.37,290.63 405.20,288.80 394.80,288.80 394.13,292.13 393.30,293.30 392.13,294.13 390.63,294.63 388.80,294.80 388.80,305.20 392.13,305.87 393.30,306.70 394.13,307.87 394.63,309.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n44" type="traffic_light" x="400.00" y="400.00" incLanes="n45ton44_0 n45ton44_1 n54ton44_0 n54ton44_1 n43ton44_0 n43ton44_1 n34ton44_0 n34ton44_1 :n44_w1_0 :n44_w2_0 :n44_w3_0 :n44_w0_0" intLanes=":n44_12_0 :n44_1_0 :n44_13_0 :n44_14_0 :n44_4_0 :n44_15_0 :n44_16_0 :n44_7_0 :n44_17_0 :n44_18_0 :n44_10_0 :n44_19_0 :n44_c0_0 :n44_c1_0 :n44_c2_0 :n44_c3_0" shape="394.80,411.20 405.20,411.20 405.87,407.87 406.70,406.70 407.87,405.87 409.37,405.37 411.20,405.20 411.20,394.80 407.87,394.13 406.70,393.30 405.87,392.13 405.37,390.63 405.20,388.80 394.80,388.80 394.13,392.13 393.30,393.30 392.13,394.13 390.63,394.63 388.80,394.80 388.80,405.20 392.13,405.87 393.30,406.70 394.13,407.87 394.63,409.37" radius="6.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="n45" type="traffic_light" x="400.00" y="500.00" incLanes="n54ton45_0 n54ton45_1 n44ton45_0 n44ton45_1 n35ton45_0 n35ton45_1 :n45_w1_0 :n45_w2_0 :n45_w0_0" intLanes=":n45_0_0 :n45_6_0 :n45_7_0 :n45_8_0 :n45_9_0 :n45_5_0 :n45_c0_0 :n45_c1_0 :n45_c2_0" shape="411.20,505.20 411.20,494.80 407.87,494.13 406.70,493.30 405.87,492.13 405.37,490.63 405.20,488.80 394.80,488.80 394.13,492.13 393.30,493.30 392.13,494.13 390.63,494.63 388.80,494.80 388.80,505.20" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n51" type="traffic_light" x="500.00" y="100.00" incLanes="n52ton51_0 n52ton51_1 n40ton51_0 n40ton51_1 n41ton51_0 n41ton51_1 :n51_w1_0 :n51_w2_0 :n51_w0_0" intLanes=":n51_6_0 :n51_1_0 :n51_2_0 :n51_7_0 :n51_8_0 :n51_9_0 :n51_c0_0 :n51_c1_0 :n51_c2_0" shape="494.80,111.20 505.20,111.20 505.20,88.80 494.80,88.80 494.13,92.13 493.30,93.30 492.13,94.13 490.63,94.63 488.80,94.80 488.80,105.20 492.13,105.87 493.30,106.70 494.13,107.87 494.63,109.37" radius="6.00">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n52" type="traffic_light" x="500.00" y="200.00" incLanes="n53ton52_0 n53ton52_1 n51ton52_0 n51ton52_1 n42ton52_0 n42ton52_1 :n52_w1_0 :n52_w2_0 :n52_w0_0" intLanes=":n52_6_0 :n52_1_0 :n52_2_0 :n52_7_0 :n52_8_0 :n52_9_0 :n52_c0_0 :n52_c1_0 :n52_c2_0" shape="494.80,211.20 505.20,211.20 505.20,188.80 494.80,188.80 494.13,192.13 493.30,193.30 492.13,194.13 490.63,194.63 488.80,194.80 488.80,205.20 492.13,205.87 493.30,206.70 494.13,207.87 494.63,209.37" radius="6.00">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n53" type="traffic_light" x="500.00" y="300.00" incLanes="n54ton53_0 n54ton53_1 n52ton53_0 n52ton53_1 n43ton53_0 n43ton53_1 :n53_w1_0 :n53_w2_0 :n53_w0_0" intLanes=":n53_6_0 :n53_1_0 :n53_2_0 :n53_7_0 :n53_8_0 :n53_9_0 :n53_c0_0 :n53_c1_0 :n53_c2_0" shape="494.80,311.20 505.20,311.20 505.20,288.80 494.80,288.80 494.13,292.13 493.30,293.30 492.13,294.13 490.63,294.63 488.80,294.80 488.80,305.20 492.13,305.87 493.30,306.70 494.13,307.87 494.63,309.37" radius="6.00">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="n54" type="traffic_light" x="500.00" y="400.00" incLanes="n45ton54_0 n45ton54_1 n53ton54_0 n53ton54_1 n44ton54_0 n44ton54_1 :n54_w1_0 :n54_w2_0 :n54_w0_0" intLanes=":n54_6_0 :n54_1_0 :n54_2_0 :n54_7_0 :n54_8_0 :n54_9_0 :n54_c0_0 :n54_c1_0 :n54_c2_0" shape="494.80,411.20 505.20,411.20 505.20,388.80 494.80,388.80 494.13,392.13 493.30,393.30 492.13,394.13 490.63,394.63 488.80,394.80 488.80,405.20 492.13,405.87 493.30,406.70 494.13,407.87 494.63,409.37" radius="6.00">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>

    <junction id=":n01_6_0" type="internal" x="-0.89" y="106.24" incLanes=":n01_1_0 n10ton01_1" intLanes=":n01_3_0 :n01_4_0 :n01_5_0 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_7_0" type="internal" x="2.17" y="107.20" incLanes=":n01_2_0" intLanes=":n01_5_0 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_8_0" type="internal" x="-1.03" y="92.80" incLanes=":n01_3_0" intLanes=":n01_0_0 :n01_1_0 :n01_5_0 :n01_c1_0 :n01_c2_0"/>
    <junction id=":n01_9_0" type="internal" x="7.20" y="97.83" incLanes=":n01_4_0" intLanes=":n01_1_0 :n01_c1_0 :n01_c2_0"/>
    <junction id=":n02_6_0" type="internal" x="-0.89" y="206.24" incLanes=":n02_1_0 n01ton02_1" intLanes=":n02_3_0 :n02_4_0 :n02_5_0 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_7_0" type="internal" x="2.17" y="207.20" incLanes=":n02_2_0" intLanes=":n02_5_0 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_8_0" type="internal" x="-1.03" y="192.80" incLanes=":n02_3_0" intLanes=":n02_0_0 :n02_1_0 :n02_5_0 :n02_c1_0 :n02_c2_0"/>
    <junction id=":n02_9_0" type="internal" x="7.20" y="197.83" incLanes=":n02_4_0" intLanes=":n02_1_0 :n02_c1_0 :n02_c2_0"/>
    <junction id=":n03_6_0" type="internal" x="-0.89" y="306.24" incLanes=":n03_1_0 n02ton03_1" intLanes=":n03_3_0 :n03_4_0 :n03_5_0 :n03_c0_0 :n03_c1_0"/>
    <junction id=":n03_7_0" type="internal" x="2.17" y="307.20" incLanes=":n03_2_0" intLanes=":n03_5_0 :n03_c0_0 :n03_c1_0"/>
    <junction id=":n03_8_0" type="internal" x="-1.03" y="292.80" incLanes=":n03_3_0" intLanes=":n03_0_0 :n03_1_0 :n03_5_0 :n03_c1_0 :n03_c2_0"/>
    <junction id=":n03_9_0" type="internal" x="7.20" y="297.83" incLanes=":n03_4_0" intLanes=":n03_1_0 :n03_c1_0 :n03_c2_0"/>
    <junction id=":n04_6_0" type="internal" x="-0.89" y="406.24" incLanes=":n04_1_0 n03ton04_1" intLanes=":n04_3_0 :n04_4_0 :n04_5_0 :n04_c0_0 :n04_c1_0"/>
    <junction id=":n04_7_0" type="internal" x="2.17" y="407.20" incLanes=":n04_2_0" intLanes=":n04_5_0 :n04_c0_0 :n04_c1_0"/>
    <junction id=":n04_8_0" type="internal" x="-1.03" y="392.80" incLanes=":n04_3_0" intLanes=":n04_0_0 :n04_1_0 :n04_5_0 :n04_c1_0 :n04_c2_0"/>
    <junction id=":n04_9_0" type="internal" x="7.20" y="397.83" incLanes=":n04_4_0" intLanes=":n04_1_0 :n04_c1_0 :n04_c2_0"/>
    <junction id=":n10_6_0" type="internal" x="92.80" y="2.17" incLanes=":n10_0_0" intLanes=":n10_3_0 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n10_7_0" type="internal" x="107.20" y="-1.03" incLanes=":n10_1_0" intLanes=":n10_3_0 :n10_4_0 :n10_5_0 :n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_8_0" type="internal" x="102.17" y="7.20" incLanes=":n10_2_0" intLanes=":n10_5_0 :n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_9_0" type="internal" x="93.76" y="-0.89" incLanes=":n10_5_0 n20ton10_1" intLanes=":n10_1_0 :n10_2_0 :n10_3_0 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n11_12_0" type="internal" x="92.80" y="102.17" incLanes=":n11_0_0" intLanes=":n11_4_0 :n11_8_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n11_13_0" type="internal" x="99.11" y="106.24" incLanes=":n11_2_0 n10ton11_1" intLanes=":n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_10_0 :n11_11_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_14_0" type="internal" x="102.17" y="107.20" incLanes=":n11_3_0" intLanes=":n11_7_0 :n11_11_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_15_0" type="internal" x="106.24" y="100.89" incLanes=":n11_5_0 n01ton11_1" intLanes=":n11_1_0 :n11_2_0 :n11_7_0 :n11_8_0 :n11_9_0 :n11_10_0 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_16_0" type="internal" x="107.20" y="97.83" incLanes=":n11_6_0" intLanes=":n11_2_0 :n11_10_0 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_17_0" type="internal" x="100.89" y="93.76" incLanes=":n11_8_0 n12ton11_1" intLanes=":n11_0_0 :n11_1_0 :n11_4_0 :n11_5_0 :n11_10_0 :n11_11_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_18_0" type="internal" x="97.83" y="92.80" incLanes=":n11_9_0" intLanes=":n11_1_0 :n11_5_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_19_0" type="internal" x="93.76" y="99.11" incLanes=":n11_11_0 n21ton11_1" intLanes=":n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_7_0 :n11_8_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n12_12_0" type="internal" x="92.80" y="202.17" incLanes=":n12_0_0" intLanes=":n12_4_0 :n12_8_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n12_13_0" type="internal" x="99.11" y="206.24" incLanes=":n12_2_0 n11ton12_1" intLanes=":n12_4_0 :n12_5_0 :n12_6_0 :n12_7_0 :n12_10_0 :n12_11_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_14_0" type="internal" x="102.17" y="207.20" incLanes=":n12_3_0" intLanes=":n12_7_0 :n12_11_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_15_0" type="internal" x="106.24" y="200.89" incLanes=":n12_5_0 n02ton12_1" intLanes=":n12_1_0 :n12_2_0 :n12_7_0 :n12_8_0 :n12_9_0 :n12_10_0 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_16_0" type="internal" x="107.20" y="197.83" incLanes=":n12_6_0" intLanes=":n12_2_0 :n12_10_0 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_17_0" type="internal" x="100.89" y="193.76" incLanes=":n12_8_0 n13ton12_1" intLanes=":n12_0_0 :n12_1_0 :n12_4_0 :n12_5_0 :n12_10_0 :n12_11_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_18_0" type="internal" x="97.83" y="192.80" incLanes=":n12_9_0" intLanes=":n12_1_0 :n12_5_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_19_0" type="internal" x="93.76" y="199.11" incLanes=":n12_11_0 n22ton12_1" intLanes=":n12_1_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_7_0 :n12_8_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n13_12_0" type="internal" x="92.80" y="302.17" incLanes=":n13_0_0" intLanes=":n13_4_0 :n13_8_0 :n13_c0_0 :n13_c3_0"/>
    <junction id=":n13_13_0" type="internal" x="99.11" y="306.24" incLanes=":n13_2_0 n12ton13_1" intLanes=":n13_4_0 :n13_5_0 :n13_6_0 :n13_7_0 :n13_10_0 :n13_11_0 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_14_0" type="internal" x="102.17" y="307.20" incLanes=":n13_3_0" intLanes=":n13_7_0 :n13_11_0 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_15_0" type="internal" x="106.24" y="300.89" incLanes=":n13_5_0 n03ton13_1" intLanes=":n13_1_0 :n13_2_0 :n13_7_0 :n13_8_0 :n13_9_0 :n13_10_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n13_16_0" type="internal" x="107.20" y="297.83" incLanes=":n13_6_0" intLanes=":n13_2_0 :n13_10_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n13_17_0" type="internal" x="100.89" y="293.76" incLanes=":n13_8_0 n14ton13_1" intLanes=":n13_0_0 :n13_1_0 :n13_4_0 :n13_5_0 :n13_10_0 :n13_11_0 :n13_c2_0 :n13_c3_0"/>
    <junction id=":n13_18_0" type="internal" x="97.83" y="292.80" incLanes=":n13_9_0" intLanes=":n13_1_0 :n13_5_0 :n13_c2_0 :n13_c3_0"/>
    <junction id=":n13_19_0" type="internal" x="93.76" y="299.11" incLanes=":n13_11_0 n23ton13_1" intLanes=":n13_1_0 :n13_2_0 :n13_3_0 :n13_4_0 :n13_7_0 :n13_8_0 :n13_c0_0 :n13_c3_0"/>
    <junction id=":n14_12_0" type="internal" x="92.80" y="402.17" incLanes=":n14_0_0" intLanes=":n14_4_0 :n14_8_0 :n14_c0_0 :n14_c3_0"/>
    <junction id=":n14_13_0" type="internal" x="99.11" y="406.24" incLanes=":n14_2_0 n13ton14_1" intLanes=":n14_4_0 :n14_5_0 :n14_6_0 :n14_7_0 :n14_10_0 :n14_11_0 :n14_c0_0 :n14_c1_0"/>
    <junction id=":n14_14_0" type="internal" x="102.17" y="407.20" incLanes=":n14_3_0" intLanes=":n14_7_0 :n14_11_0 :n14_c0_0 :n14_c1_0"/>
    <junction id=":n14_15_0" type="internal" x="106.24" y="400.89" incLanes=":n14_5_0 n04ton14_1" intLanes=":n14_1_0 :n14_2_0 :n14_7_0 :n14_8_0 :n14_9_0 :n14_10_0 :n14_c1_0 :n14_c2_0"/>
    <junction id=":n14_16_0" type="internal" x="107.20" y="397.83" incLanes=":n14_6_0" intLanes=":n14_2_0 :n14_10_0 :n14_c1_0 :n14_c2_0"/>
    <junction id=":n14_17_0" type="internal" x="100.89" y="393.76" incLanes=":n14_8_0 n15ton14_1" intLanes=":n14_0_0 :n14_1_0 :n14_4_0 :n14_5_0 :n14_10_0 :n14_11_0 :n14_c2_0 :n14_c3_0"/>
    <junction id=":n14_18_0" type="internal" x="97.83" y="392.80" incLanes=":n14_9_0" intLanes=":n14_1_0 :n14_5_0 :n14_c2_0 :n14_c3_0"/>
    <junction id=":n14_19_0" type="internal" x="93.76" y="399.11" incLanes=":n14_11_0 n24ton14_1" intLanes=":n14_1_0 :n14_2_0 :n14_3_0 :n14_4_0 :n14_7_0 :n14_8_0 :n14_c0_0 :n14_c3_0"/>
    <junction id=":n15_6_0" type="internal" x="106.24" y="500.89" incLanes=":n15_1_0 n04ton15_1" intLanes=":n15_3_0 :n15_4_0 :n15_5_0 :n15_c0_0 :n15_c1_0"/>
    <junction id=":n15_7_0" type="internal" x="107.20" y="497.83" incLanes=":n15_2_0" intLanes=":n15_5_0 :n15_c0_0 :n15_c1_0"/>
    <junction id=":n15_8_0" type="internal" x="92.80" y="501.03" incLanes=":n15_3_0" intLanes=":n15_0_0 :n15_1_0 :n15_5_0 :n15_c1_0 :n15_c2_0"/>
    <junction id=":n15_9_0" type="internal" x="97.83" y="492.80" incLanes=":n15_4_0" intLanes=":n15_1_0 :n15_c1_0 :n15_c2_0"/>
    <junction id=":n20_6_0" type="internal" x="192.80" y="2.17" incLanes=":n20_0_0" intLanes=":n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n20_7_0" type="internal" x="207.20" y="-1.03" incLanes=":n20_1_0" intLanes=":n20_3_0 :n20_4_0 :n20_5_0 :n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_8_0" type="internal" x="202.17" y="7.20" incLanes=":n20_2_0" intLanes=":n20_5_0 :n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_9_0" type="internal" x="193.76" y="-0.89" incLanes=":n20_5_0 n30ton20_1" intLanes=":n20_1_0 :n20_2_0 :n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_12_0" type="internal" x="192.80" y="102.17" incLanes=":n21_0_0" intLanes=":n21_4_0 :n21_8_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n21_13_0" type="internal" x="199.11" y="106.24" incLanes=":n21_2_0 n20ton21_1" intLanes=":n21_4_0 :n21_5_0 :n21_6_0 :n21_7_0 :n21_10_0 :n21_11_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_14_0" type="internal" x="202.17" y="107.20" incLanes=":n21_3_0" intLanes=":n21_7_0 :n21_11_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_15_0" type="internal" x="206.24" y="100.89" incLanes=":n21_5_0 n11ton21_1" intLanes=":n21_1_0 :n21_2_0 :n21_7_0 :n21_8_0 :n21_9_0 :n21_10_0 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_16_0" type="internal" x="207.20" y="97.83" incLanes=":n21_6_0" intLanes=":n21_2_0 :n21_10_0 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_17_0" type="internal" x="200.89" y="93.76" incLanes=":n21_8_0 n22ton21_1" intLanes=":n21_0_0 :n21_1_0 :n21_4_0 :n21_5_0 :n21_10_0 :n21_11_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_18_0" type="internal" x="197.83" y="92.80" incLanes=":n21_9_0" intLanes=":n21_1_0 :n21_5_0 :n21_c2_0 :n21_c3_0"/>
    <junction id=":n21_19_0" type="internal" x="193.76" y="99.11" incLanes=":n21_11_0 n31ton21_1" intLanes=":n21_1_0 :n21_2_0 :n21_3_0 :n21_4_0 :n21_7_0 :n21_8_0 :n21_c0_0 :n21_c3_0"/>
    <junction id=":n22_12_0" type="internal" x="192.80" y="202.17" incLanes=":n22_0_0" intLanes=":n22_4_0 :n22_8_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n22_13_0" type="internal" x="199.11" y="206.24" incLanes=":n22_2_0 n21ton22_1" intLanes=":n22_4_0 :n22_5_0 :n22_6_0 :n22_7_0 :n22_10_0 :n22_11_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_14_0" type="internal" x="202.17" y="207.20" incLanes=":n22_3_0" intLanes=":n22_7_0 :n22_11_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_15_0" type="internal" x="206.24" y="200.89" incLanes=":n22_5_0 n12ton22_1" intLanes=":n22_1_0 :n22_2_0 :n22_7_0 :n22_8_0 :n22_9_0 :n22_10_0 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_16_0" type="internal" x="207.20" y="197.83" incLanes=":n22_6_0" intLanes=":n22_2_0 :n22_10_0 :n22_c1_0 :n22_c2_0"/>
    <junction id=":n22_17_0" type="internal" x="200.89" y="193.76" incLanes=":n22_8_0 n23ton22_1" intLanes=":n22_0_0 :n22_1_0 :n22_4_0 :n22_5_0 :n22_10_0 :n22_11_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_18_0" type="internal" x="197.83" y="192.80" incLanes=":n22_9_0" intLanes=":n22_1_0 :n22_5_0 :n22_c2_0 :n22_c3_0"/>
    <junction id=":n22_19_0" type="internal" x="193.76" y="199.11" incLanes=":n22_11_0 n32ton22_1" intLanes=":n22_1_0 :n22_2_0 :n22_3_0 :n22_4_0 :n22_7_0 :n22_8_0 :n22_c0_0 :n22_c3_0"/>
    <junction id=":n23_12_0" type="internal" x="192.80" y="302.17" incLanes=":n23_0_0" intLanes=":n23_4_0 :n23_8_0 :n23_c0_0 :n23_c3_0"/>
    <junction id=":n23_13_0" type="internal" x="199.11" y="306.24" incLanes=":n23_2_0 n22ton23_1" intLanes=":n23_4_0 :n23_5_0 :n23_6_0 :n23_7_0 :n23_10_0 :n23_11_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_14_0" type="internal" x="202.17" y="307.20" incLanes=":n23_3_0" intLanes=":n23_7_0 :n23_11_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_15_0" type="internal" x="206.24" y="300.89" incLanes=":n23_5_0 n13ton23_1" intLanes=":n23_1_0 :n23_2_0 :n23_7_0 :n23_8_0 :n23_9_0 :n23_10_0 :n23_c1_0 :n23_c2_0"/>
    <junction id=":n23_16_0" type="internal" x="207.20" y="297.83" incLanes=":n23_6_0" intLanes=":n23_2_0 :n23_10_0 :n23_c1_0 :n23_c2_0"/>
    <junction id=":n23_17_0" type="internal" x="200.89" y="293.76" incLanes=":n23_8_0 n24ton23_1" intLanes=":n23_0_0 :n23_1_0 :n23_4_0 :n23_5_0 :n23_10_0 :n23_11_0 :n23_c2_0 :n23_c3_0"/>
    <junction id=":n23_18_0" type="internal" x="197.83" y="292.80" incLanes=":n23_9_0" intLanes=":n23_1_0 :n23_5_0 :n23_c2_0 :n23_c3_0"/>
    <junction id=":n23_19_0" type="internal" x="193.76" y="299.11" incLanes=":n23_11_0 n33ton23_1" intLanes=":n23_1_0 :n23_2_0 :n23_3_0 :n23_4_0 :n23_7_0 :n23_8_0 :n23_c0_0 :n23_c3_0"/>
    <junction id=":n24_12_0" type="internal" x="192.80" y="402.17" incLanes=":n24_0_0" intLanes=":n24_4_0 :n24_8_0 :n24_c0_0 :n24_c3_0"/>
    <junction id=":n24_13_0" type="internal" x="199.11" y="406.24" incLanes=":n24_2_0 n23ton24_1" intLanes=":n24_4_0 :n24_5_0 :n24_6_0 :n24_7_0 :n24_10_0 :n24_11_0 :n24_c0_0 :n24_c1_0"/>
    <junction id=":n24_14_0" type="internal" x="202.17" y="407.20" incLanes=":n24_3_0" intLanes=":n24_7_0 :n24_11_0 :n24_c0_0 :n24_c1_0"/>
    <junction id=":n24_15_0" type="internal" x="206.24" y="400.89" incLanes=":n24_5_0 n14ton24_1" intLanes=":n24_1_0 :n24_2_0 :n24_7_0 :n24_8_0 :n24_9_0 :n24_10_0 :n24_c1_0 :n24_c2_0"/>
    <junction id=":n24_16_0" type="internal" x="207.20" y="397.83" incLanes=":n24_6_0" intLanes=":n24_2_0 :n24_10_0 :n24_c1_0 :n24_c2_0"/>
    <junction id=":n24_17_0" type="internal" x="200.89" y="393.76" incLanes=":n24_8_0 n25ton24_1" intLanes=":n24_0_0 :n24_1_0 :n24_4_0 :n24_5_0 :n24_10_0 :n24_11_0 :n24_c2_0 :n24_c3_0"/>
    <junction id=":n24_18_0" type="internal" x="197.83" y="392.80" incLanes=":n24_9_0" intLanes=":n24_1_0 :n24_5_0 :n24_c2_0 :n24_c3_0"/>
    <junction id=":n24_19_0" type="internal" x="193.76" y="399.11" incLanes=":n24_11_0 n34ton24_1" intLanes=":n24_1_0 :n24_2_0 :n24_3_0 :n24_4_0 :n24_7_0 :n24_8_0 :n24_c0_0 :n24_c3_0"/>
    <junction id=":n25_6_0" type="internal" x="206.24" y="500.89" incLanes=":n25_1_0 n15ton25_1" intLanes=":n25_3_0 :n25_4_0 :n25_5_0 :n25_c0_0 :n25_c1_0"/>
    <junction id=":n25_7_0" type="internal" x="207.20" y="497.83" incLanes=":n25_2_0" intLanes=":n25_5_0 :n25_c0_0 :n25_c1_0"/>
    <junction id=":n25_8_0" type="internal" x="192.80" y="501.03" incLanes=":n25_3_0" intLanes=":n25_0_0 :n25_1_0 :n25_5_0 :n25_c1_0 :n25_c2_0"/>
    <junction id=":n25_9_0" type="internal" x="197.83" y="492.80" incLanes=":n25_4_0" intLanes=":n25_1_0 :n25_c1_0 :n25_c2_0"/>
    <junction id=":n30_6_0" type="internal" x="292.80" y="2.17" incLanes=":n30_0_0" intLanes=":n30_3_0 :n30_c0_0 :n30_c2_0"/>
    <junction id=":n30_7_0" type="internal" x="307.20" y="-1.03" incLanes=":n30_1_0" intLanes=":n30_3_0 :n30_4_0 :n30_5_0 :n30_c0_0 :n30_c1_0"/>
    <junction id=":n30_8_0" type="internal" x="302.17" y="7.20" incLanes=":n30_2_0" intLanes=":n30_5_0 :n30_c0_0 :n30_c1_0"/>
    <junction id=":n30_9_0" type="internal" x="293.76" y="-0.89" incLanes=":n30_5_0 n40ton30_1" intLanes=":n30_1_0 :n30_2_0 :n30_3_0 :n30_c0_0 :n30_c2_0"/>
    <junction id=":n31_12_0" type="internal" x="292.80" y="102.17" incLanes=":n31_0_0" intLanes=":n31_4_0 :n31_8_0 :n31_c0_0 :n31_c3_0"/>
    <junction id=":n31_13_0" type="internal" x="299.11" y="106.24" incLanes=":n31_2_0 n30ton31_1" intLanes=":n31_4_0 :n31_5_0 :n31_6_0 :n31_7_0 :n31_10_0 :n31_11_0 :n31_c0_0 :n31_c1_0"/>
    <junction id=":n31_14_0" type="internal" x="302.17" y="107.20" incLanes=":n31_3_0" intLanes=":n31_7_0 :n31_11_0 :n31_c0_0 :n31_c1_0"/>
    <junction id=":n31_15_0" type="internal" x="306.24" y="100.89" incLanes=":n31_5_0 n21ton31_1" intLanes=":n31_1_0 :n31_2_0 :n31_7_0 :n31_8_0 :n31_9_0 :n31_10_0 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n31_16_0" type="internal" x="307.20" y="97.83" incLanes=":n31_6_0" intLanes=":n31_2_0 :n31_10_0 :n31_c1_0 :n31_c2_0"/>
    <junction id=":n31_17_0" type="internal" x="300.89" y="93.76" incLanes=":n31_8_0 n32ton31_1" intLanes=":n31_0_0 :n31_1_0 :n31_4_0 :n31_5_0 :n31_10_0 :n31_11_0 :n31_c2_0 :n31_c3_0"/>
    <junction id=":n31_18_0" type="internal" x="297.83" y="92.80" incLanes=":n31_9_0" intLanes=":n31_1_0 :n31_5_0 :n31_c2_0 :n31_c3_0"/>
    <junction id=":n31_19_0" type="internal" x="293.76" y="99.11" incLanes=":n31_11_0 n41ton31_1" intLanes=":n31_1_0 :n31_2_0 :n31_3_0 :n31_4_0 :n31_7_0 :n31_8_0 :n31_c0_0 :n31_c3_0"/>
    <junction id=":n32_12_0" type="internal" x="292.80" y="202.17" incLanes=":n32_0_0" intLanes=":n32_4_0 :n32_8_0 :n32_c0_0 :n32_c3_0"/>
    <junction id=":n32_13_0" type="internal" x="299.11" y="206.24" incLanes=":n32_2_0 n31ton32_1" intLanes=":n32_4_0 :n32_5_0 :n32_6_0 :n32_7_0 :n32_10_0 :n32_11_0 :n32_c0_0 :n32_c1_0"/>
    <junction id=":n32_14_0" type="internal" x="302.17" y="207.20" incLanes=":n32_3_0" intLanes=":n32_7_0 :n32_11_0 :n32_c0_0 :n32_c1_0"/>
    <junction id=":n32_15_0" type="internal" x="306.24" y="200.89" incLanes=":n32_5_0 n22ton32_1" intLanes=":n32_1_0 :n32_2_0 :n32_7_0 :n32_8_0 :n32_9_0 :n32_10_0 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_16_0" type="internal" x="307.20" y="197.83" incLanes=":n32_6_0" intLanes=":n32_2_0 :n32_10_0 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_17_0" type="internal" x="300.89" y="193.76" incLanes=":n32_8_0 n33ton32_1" intLanes=":n32_0_0 :n32_1_0 :n32_4_0 :n32_5_0 :n32_10_0 :n32_11_0 :n32_c2_0 :n32_c3_0"/>
    <junction id=":n32_18_0" type="internal" x="297.83" y="192.80" incLanes=":n32_9_0" intLanes=":n32_1_0 :n32_5_0 :n32_c2_0 :n32_c3_0"/>
    <junction id=":n32_19_0" type="internal" x="293.76" y="199.11" incLanes=":n32_11_0 n42ton32_1" intLanes=":n32_1_0 :n32_2_0 :n32_3_0 :n32_4_0 :n32_7_0 :n32_8_0 :n32_c0_0 :n32_c3_0"/>
    <junction id=":n33_12_0" type="internal" x="292.80" y="302.17" incLanes=":n33_0_0" intLanes=":n33_4_0 :n33_8_0 :n33_c0_0 :n33_c3_0"/>
    <junction id=":n33_13_0" type="internal" x="299.11" y="306.24" incLanes=":n33_2_0 n32ton33_1" intLanes=":n33_4_0 :n33_5_0 :n33_6_0 :n33_7_0 :n33_10_0 :n33_11_0 :n33_c0_0 :n33_c1_0"/>
    <junction id=":n33_14_0" type="internal" x="302.17" y="307.20" incLanes=":n33_3_0" intLanes=":n33_7_0 :n33_11_0 :n33_c0_0 :n33_c1_0"/>
    <junction id=":n33_15_0" type="internal" x="306.24" y="300.89" incLanes=":n33_5_0 n23ton33_1" intLanes=":n33_1_0 :n33_2_0 :n33_7_0 :n33_8_0 :n33_9_0 :n33_10_0 :n33_c1_0 :n33_c2_0"/>
    <junction id=":n33_16_0" type="internal" x="307.20" y="297.83" incLanes=":n33_6_0" intLanes=":n33_2_0 :n33_10_0 :n33_c1_0 :n33_c2_0"/>
    <junction id=":n33_17_0" type="internal" x="300.89" y="293.76" incLanes=":n33_8_0 n34ton33_1" intLanes=":n33_0_0 :n33_1_0 :n33_4_0 :n33_5_0 :n33_10_0 :n33_11_0 :n33_c2_0 :n33_c3_0"/>
    <junction id=":n33_18_0" type="internal" x="297.83" y="292.80" incLanes=":n33_9_0" intLanes=":n33_1_0 :n33_5_0 :n33_c2_0 :n33_c3_0"/>
    <junction id=":n33_19_0" type="internal" x="293.76" y="299.11" incLanes=":n33_11_0 n43ton33_1" intLanes=":n33_1_0 :n33_2_0 :n33_3_0 :n33_4_0 :n33_7_0 :n33_8_0 :n33_c0_0 :n33_c3_0"/>
    <junction id=":n34_12_0" type="internal" x="292.80" y="402.17" incLanes=":n34_0_0" intLanes=":n34_4_0 :n34_8_0 :n34_c0_0 :n34_c3_0"/>
    <junction id=":n34_13_0" type="internal" x="299.11" y="406.24" incLanes=":n34_2_0 n33ton34_1" intLanes=":n34_4_0 :n34_5_0 :n34_6_0 :n34_7_0 :n34_10_0 :n34_11_0 :n34_c0_0 :n34_c1_0"/>
    <junction id=":n34_14_0" type="internal" x="302.17" y="407.20" incLanes=":n34_3_0" intLanes=":n34_7_0 :n34_11_0 :n34_c0_0 :n34_c1_0"/>
    <junction id=":n34_15_0" type="internal" x="306.24" y="400.89" incLanes=":n34_5_0 n24ton34_1" intLanes=":n34_1_0 :n34_2_0 :n34_7_0 :n34_8_0 :n34_9_0 :n34_10_0 :n34_c1_0 :n34_c2_0"/>
    <junction id=":n34_16_0" type="internal" x="307.20" y="397.83" incLanes=":n34_6_0" intLanes=":n34_2_0 :n34_10_0 :n34_c1_0 :n34_c2_0"/>
    <junction id=":n34_17_0" type="internal" x="300.89" y="393.76" incLanes=":n34_8_0 n35ton34_1" intLanes=":n34_0_0 :n34_1_0 :n34_4_0 :n34_5_0 :n34_10_0 :n34_11_0 :n34_c2_0 :n34_c3_0"/>
    <junction id=":n34_18_0" type="internal" x="297.83" y="392.80" incLanes=":n34_9_0" intLanes=":n34_1_0 :n34_5_0 :n34_c2_0 :n34_c3_0"/>
    <junction id=":n34_19_0" type="internal" x="293.76" y="399.11" incLanes=":n34_11_0 n44ton34_1" intLanes=":n34_1_0 :n34_2_0 :n34_3_0 :n34_4_0 :n34_7_0 :n34_8_0 :n34_c0_0 :n34_c3_0"/>
    <junction id=":n35_6_0" type="internal" x="306.24" y="500.89" incLanes=":n35_1_0 n25ton35_1" intLanes=":n35_3_0 :n35_4_0 :n35_5_0 :n35_c0_0 :n35_c1_0"/>
    <junction id=":n35_7_0" type="internal" x="307.20" y="497.83" incLanes=":n35_2_0" intLanes=":n35_5_0 :n35_c0_0 :n35_c1_0"/>
    <junction id=":n35_8_0" type="internal" x="292.80" y="501.03" incLanes=":n35_3_0" intLanes=":n35_0_0 :n35_1_0 :n35_5_0 :n35_c1_0 :n35_c2_0"/>
    <junction id=":n35_9_0" type="internal" x="297.83" y="492.80" incLanes=":n35_4_0" intLanes=":n35_1_0 :n35_c1_0 :n35_c2_0"/>
    <junction id=":n40_6_0" type="internal" x="392.80" y="2.17" incLanes=":n40_0_0" intLanes=":n40_3_0 :n40_c0_0 :n40_c2_0"/>
    <junction id=":n40_7_0" type="internal" x="407.20" y="-1.03" incLanes=":n40_1_0" intLanes=":n40_3_0 :n40_4_0 :n40_5_0 :n40_c0_0 :n40_c1_0"/>
    <junction id=":n40_8_0" type="internal" x="402.17" y="7.20" incLanes=":n40_2_0" intLanes=":n40_5_0 :n40_c0_0 :n40_c1_0"/>
    <junction id=":n40_9_0" type="internal" x="393.76" y="-0.89" incLanes=":n40_5_0 n51ton40_1" intLanes=":n40_1_0 :n40_2_0 :n40_3_0 :n40_c0_0 :n40_c2_0"/>
    <junction id=":n41_12_0" type="internal" x="392.80" y="102.17" incLanes=":n41_0_0" intLanes=":n41_4_0 :n41_8_0 :n41_c0_0 :n41_c3_0"/>
    <junction id=":n41_13_0" type="internal" x="399.11" y="106.24" incLanes=":n41_2_0 n40ton41_1" intLanes=":n41_4_0 :n41_5_0 :n41_6_0 :n41_7_0 :n41_10_0 :n41_11_0 :n41_c0_0 :n41_c1_0"/>
    <junction id=":n41_14_0" type="internal" x="402.17" y="107.20" incLanes=":n41_3_0" intLanes=":n41_7_0 :n41_11_0 :n41_c0_0 :n41_c1_0"/>
    <junction id=":n41_15_0" type="internal" x="406.24" y="100.89" incLanes=":n41_5_0 n31ton41_1" intLanes=":n41_1_0 :n41_2_0 :n41_7_0 :n41_8_0 :n41_9_0 :n41_10_0 :n41_c1_0 :n41_c2_0"/>
    <junction id=":n41_16_0" type="internal" x="407.20" y="97.83" incLanes=":n41_6_0" intLanes=":n41_2_0 :n41_10_0 :n41_c1_0 :n41_c2_0"/>
    <junction id=":n41_17_0" type="internal" x="400.89" y="93.76" incLanes=":n41_8_0 n42ton41_1" intLanes=":n41_0_0 :n41_1_0 :n41_4_0 :n41_5_0 :n41_10_0 :n41_11_0 :n41_c2_0 :n41_c3_0"/>
    <junction id=":n41_18_0" type="internal" x="397.83" y="92.80" incLanes=":n41_9_0" intLanes=":n41_1_0 :n41_5_0 :n41_c2_0 :n41_c3_0"/>
    <junction id=":n41_19_0" type="internal" x="393.76" y="99.11" incLanes=":n41_11_0 n51ton41_1" intLanes=":n41_1_0 :n41_2_0 :n41_3_0 :n41_4_0 :n41_7_0 :n41_8_0 :n41_c0_0 :n41_c3_0"/>
    <junction id=":n42_12_0" type="internal" x="392.80" y="202.17" incLanes=":n42_0_0" intLanes=":n42_4_0 :n42_8_0 :n42_c0_0 :n42_c3_0"/>
    <junction id=":n42_13_0" type="internal" x="399.11" y="206.24" incLanes=":n42_2_0 n41ton42_1" intLanes=":n42_4_0 :n42_5_0 :n42_6_0 :n42_7_0 :n42_10_0 :n42_11_0 :n42_c0_0 :n42_c1_0"/>
    <junction id=":n42_14_0" type="internal" x="402.17" y="207.20" incLanes=":n42_3_0" intLanes=":n42_7_0 :n42_11_0 :n42_c0_0 :n42_c1_0"/>
    <junction id=":n42_15_0" type="internal" x="406.24" y="200.89" incLanes=":n42_5_0 n32ton42_1" intLanes=":n42_1_0 :n42_2_0 :n42_7_0 :n42_8_0 :n42_9_0 :n42_10_0 :n42_c1_0 :n42_c2_0"/>
    <junction id=":n42_16_0" type="internal" x="407.20" y="197.83" incLanes=":n42_6_0" intLanes=":n42_2_0 :n42_10_0 :n42_c1_0 :n42_c2_0"/>
    <junction id=":n42_17_0" type="internal" x="400.89" y="193.76" incLanes=":n42_8_0 n43ton42_1" intLanes=":n42_0_0 :n42_1_0 :n42_4_0 :n42_5_0 :n42_10_0 :n42_11_0 :n42_c2_0 :n42_c3_0"/>
    <junction id=":n42_18_0" type="internal" x="397.83" y="192.80" incLanes=":n42_9_0" intLanes=":n42_1_0 :n42_5_0 :n42_c2_0 :n42_c3_0"/>
    <junction id=":n42_19_0" type="internal" x="393.76" y="199.11" incLanes=":n42_11_0 n52ton42_1" intLanes=":n42_1_0 :n42_2_0 :n42_3_0 :n42_4_0 :n42_7_0 :n42_8_0 :n42_c0_0 :n42_c3_0"/>
    <junction id=":n43_12_0" type="internal" x="392.80" y="302.17" incLanes=":n43_0_0" intLanes=":n43_4_0 :n43_8_0 :n43_c0_0 :n43_c3_0"/>
    <junction id=":n43_13_0" type="internal" x="399.11" y="306.24" incLanes=":n43_2_0 n42ton43_1" intLanes=":n43_4_0 :n43_5_0 :n43_6_0 :n43_7_0 :n43_10_0 :n43_11_0 :n43_c0_0 :n43_c1_0"/>
    <junction id=":n43_14_0" type="internal" x="402.17" y="307.20" incLanes=":n43_3_0" intLanes=":n43_7_0 :n43_11_0 :n43_c0_0 :n43_c1_0"/>
    <junction id=":n43_15_0" type="internal" x="406.24" y="300.89" incLanes=":n43_5_0 n33ton43_1" intLanes=":n43_1_0 :n43_2_0 :n43_7_0 :n43_8_0 :n43_9_0 :n43_10_0 :n43_c1_0 :n43_c2_0"/>
    <junction id=":n43_16_0" type="internal" x="407.20" y="297.83" incLanes=":n43_6_0" intLanes=":n43_2_0 :n43_10_0 :n43_c1_0 :n43_c2_0"/>
    <junction id=":n43_17_0" type="internal" x="400.89" y="293.76" incLanes=":n43_8_0 n44ton43_1" intLanes=":n43_0_0 :n43_1_0 :n43_4_0 :n43_5_0 :n43_10_0 :n43_11_0 :n43_c2_0 :n43_c3_0"/>
    <junction id=":n43_18_0" type="internal" x="397.83" y="292.80" incLanes=":n43_9_0" intLanes=":n43_1_0 :n43_5_0 :n43_c2_0 :n43_c3_0"/>
    <junction id=":n43_19_0" type="internal" x="393.76" y="299.11" incLanes=":n43_11_0 n53ton43_1" intLanes=":n43_1_0 :n43_2_0 :n43_3_0 :n43_4_0 :n43_7_0 :n43_8_0 :n43_c0_0 :n43_c3_0"/>
    <junction id=":n44_12_0" type="internal" x="392.80" y="402.17" incLanes=":n44_0_0" intLanes=":n44_4_0 :n44_8_0 :n44_c0_0 :n44_c3_0"/>
    <junction id=":n44_13_0" type="internal" x="399.11" y="406.24" incLanes=":n44_2_0 n43ton44_1" intLanes=":n44_4_0 :n44_5_0 :n44_6_0 :n44_7_0 :n44_10_0 :n44_11_0 :n44_c0_0 :n44_c1_0"/>
    <junction id=":n44_14_0" type="internal" x="402.17" y="407.20" incLanes=":n44_3_0" intLanes=":n44_7_0 :n44_11_0 :n44_c0_0 :n44_c1_0"/>
    <junction id=":n44_15_0" type="internal" x="406.24" y="400.89" incLanes=":n44_5_0 n34ton44_1" intLanes=":n44_1_0 :n44_2_0 :n44_7_0 :n44_8_0 :n44_9_0 :n44_10_0 :n44_c1_0 :n44_c2_0"/>
    <junction id=":n44_16_0" type="internal" x="407.20" y="397.83" incLanes=":n44_6_0" intLanes=":n44_2_0 :n44_10_0 :n44_c1_0 :n44_c2_0"/>
    <junction id=":n44_17_0" type="internal" x="400.89" y="393.76" incLanes=":n44_8_0 n45ton44_1" intLanes=":n44_0_0 :n44_1_0 :n44_4_0 :n44_5_0 :n44_10_0 :n44_11_0 :n44_c2_0 :n44_c3_0"/>
    <junction id=":n44_18_0" type="internal" x="397.83" y="392.80" incLanes=":n44_9_0" intLanes=":n44_1_0 :n44_5_0 :n44_c2_0 :n44_c3_0"/>
    <junction id=":n44_19_0" type="internal" x="393.76" y="399.11" incLanes=":n44_11_0 n54ton44_1" intLanes=":n44_1_0 :n44_2_0 :n44_3_0 :n44_4_0 :n44_7_0 :n44_8_0 :n44_c0_0 :n44_c3_0"/>
    <junction id=":n45_6_0" type="internal" x="406.24" y="500.89" incLanes=":n45_1_0 n35ton45_1" intLanes=":n45_3_0 :n45_4_0 :n45_5_0 :n45_c0_0 :n45_c1_0"/>
    <junction id=":n45_7_0" type="internal" x="407.20" y="497.83" incLanes=":n45_2_0" intLanes=":n45_5_0 :n45_c0_0 :n45_c1_0"/>
    <junction id=":n45_8_0" type="internal" x="392.80" y="501.03" incLanes=":n45_3_0" intLanes=":n45_0_0 :n45_1_0 :n45_5_0 :n45_c1_0 :n45_c2_0"/>
    <junction id=":n45_9_0" type="internal" x="397.83" y="492.80" incLanes=":n45_4_0" intLanes=":n45_1_0 :n45_c1_0 :n45_c2_0"/>
    <junction id=":n51_6_0" type="internal" x="492.80" y="102.17" incLanes=":n51_0_0" intLanes=":n51_3_0 :n51_c0_0 :n51_c2_0"/>
    <junction id=":n51_7_0" type="internal" x="500.89" y="93.76" incLanes=":n51_3_0 n52ton51_1" intLanes=":n51_0_0 :n51_1_0 :n51_5_0 :n51_c1_0 :n51_c2_0"/>
    <junction id=":n51_8_0" type="internal" x="497.83" y="92.80" incLanes=":n51_4_0" intLanes=":n51_1_0 :n51_c1_0 :n51_c2_0"/>
    <junction id=":n51_9_0" type="internal" x="501.03" y="107.20" incLanes=":n51_5_0" intLanes=":n51_1_0 :n51_2_0 :n51_3_0 :n51_c0_0 :n51_c2_0"/>
    <junction id=":n52_6_0" type="internal" x="492.80" y="202.17" incLanes=":n52_0_0" intLanes=":n52_3_0 :n52_c0_0 :n52_c2_0"/>
    <junction id=":n52_7_0" type="internal" x="500.89" y="193.76" incLanes=":n52_3_0 n53ton52_1" intLanes=":n52_0_0 :n52_1_0 :n52_5_0 :n52_c1_0 :n52_c2_0"/>
    <junction id=":n52_8_0" type="internal" x="497.83" y="192.80" incLanes=":n52_4_0" intLanes=":n52_1_0 :n52_c1_0 :n52_c2_0"/>
    <junction id=":n52_9_0" type="internal" x="501.03" y="207.20" incLanes=":n52_5_0" intLanes=":n52_1_0 :n52_2_0 :n52_3_0 :n52_c0_0 :n52_c2_0"/>
    <junction id=":n53_6_0" type="internal" x="492.80" y="302.17" incLanes=":n53_0_0" intLanes=":n53_3_0 :n53_c0_0 :n53_c2_0"/>
    <junction id=":n53_7_0" type="internal" x="500.89" y="293.76" incLanes=":n53_3_0 n54ton53_1" intLanes=":n53_0_0 :n53_1_0 :n53_5_0 :n53_c1_0 :n53_c2_0"/>
    <junction id=":n53_8_0" type="internal" x="497.83" y="292.80" incLanes=":n53_4_0" intLanes=":n53_1_0 :n53_c1_0 :n53_c2_0"/>
    <junction id=":n53_9_0" type="internal" x="501.03" y="307.20" incLanes=":n53_5_0" intLanes=":n53_1_0 :n53_2_0 :n53_3_0 :n53_c0_0 :n53_c2_0"/>
    <junction id=":n54_6_0" type="internal" x="492.80" y="402.17" incLanes=":n54_0_0" intLanes=":n54_3_0 :n54_c0_0 :n54_c2_0"/>
    <junction id=":n54_7_0" type="internal" x="500.89" y="393.76" incLanes=":n54_3_0 n45ton54_1" intLanes=":n54_0_0 :n54_1_0 :n54_5_0 :n54_c1_0 :n54_c2_0"/>
    <junction id=":n54_8_0" type="internal" x="497.83" y="392.80" incLanes=":n54_4_0" intLanes=":n54_1_0 :n54_c1_0 :n54_c2_0"/>
    <junction id=":n54_9_0" type="internal" x="501.03" y="407.20" incLanes=":n54_5_0" intLanes=":n54_1_0 :n54_2_0 :n54_3_0 :n54_c0_0 :n54_c2_0"/>

    <connection from="n01ton02" to="n02ton12" fromLane="1" toLane="1" via=":n02_4_0" tl="n02" linkIndex="4" dir="r" state="o"/>
    <connection from="n01ton02" to="n02ton03" fromLane="1" toLane="1" via=":n02_5_0" tl="n02" linkIndex="5" dir="s" state="o"/>
    <connection from="n01ton10" to="n10ton20" fromLane="1" toLane="1" via=":n10_4_0" tl="n10" linkIndex="4" dir="s" state="o"/>
    <connection from="n01ton10" to="n10ton11" fromLane="1" toLane="1" via=":n10_5_0" tl="n10" linkIndex="5" dir="l" state="o"/>
    <connection from="n01ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_9_0" tl="n11" linkIndex="9" dir="r" state="o"/>
    <connection from="n01ton11" to="n11ton21" fromLane="1" toLane="1" via=":n11_10_0" tl="n11" linkIndex="10" dir="s" state="o"/>
    <connection from="n01ton11" to="n11ton12" fromLane="1" toLane="1" via=":n11_11_0" tl="n11" linkIndex="11" dir="l" state="o"/>
    <connection from="n02ton01" to="n01ton10" fromLane="1" toLane="1" via=":n01_0_0" tl="n01" linkIndex="0" dir="s" state="o"/>
    <connection from="n02ton01" to="n01ton11" fromLane="1" toLane="1" via=":n01_1_0" tl="n01" linkIndex="1" dir="l" state="o"/>
    <connection from="n02ton03" to="n03ton13" fromLane="1" toLane="1" via=":n03_4_0" tl="n03" linkIndex="4" dir="r" state="o"/>
    <connection from="n02ton03" to="n03ton04" fromLane="1" toLane="1" via=":n03_5_0" tl="n03" linkIndex="5" dir="s" state="o"/>
    <connection from="n02ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_9_0" tl="n12" linkIndex="9" dir="r" state="o"/>
    <connection from="n02ton12" to="n12ton22" fromLane="1" toLane="1" via=":n12_10_0" tl="n12" linkIndex="10" dir="s" state="o"/>
    <connection from="n02ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_11_0" tl="n12" linkIndex="11" dir="l" state="o"/>
    <connection from="n03ton02" to="n02ton01" fromLane="1" toLane="1" via=":n02_0_0" tl="n02" linkIndex="0" dir="s" state="o"/>
    <connection from="n03ton02" to="n02ton12" fromLane="1" toLane="1" via=":n02_1_0" tl="n02" linkIndex="1" dir="l" state="o"/>
    <connection from="n03ton04" to="n04ton14" fromLane="1" toLane="1" via=":n04_4_0" tl="n04" linkIndex="4" dir="r" state="o"/>
    <connection from="n03ton04" to="n04ton15" fromLane="1" toLane="1" via=":n04_5_0" tl="n04" linkIndex="5" dir="s" state="o"/>
    <connection from="n03ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_9_0" tl="n13" linkIndex="9" dir="r" state="o"/>
    <connection from="n03ton13" to="n13ton23" fromLane="1" toLane="1" via=":n13_10_0" tl="n13" linkIndex="10" dir="s" state="o"/>
    <connection from="n03ton13" to="n13ton14" fromLane="1" toLane="1" via=":n13_11_0" tl="n13" linkIndex="11" dir="l" state="o"/>
    <connection from="n04ton03" to="n03ton02" fromLane="1" toLane="1" via=":n03_0_0" tl="n03" linkIndex="0" dir="s" state="o"/>
    <connection from="n04ton03" to="n03ton13" fromLane="1" toLane="1" via=":n03_1_0" tl="n03" linkIndex="1" dir="l" state="o"/>
    <connection from="n04ton14" to="n14ton13" fromLane="1" toLane="1" via=":n14_9_0" tl="n14" linkIndex="9" dir="r" state="o"/>
    <connection from="n04ton14" to="n14ton24" fromLane="1" toLane="1" via=":n14_10_0" tl="n14" linkIndex="10" dir="s" state="o"/>
    <connection from="n04ton14" to="n14ton15" fromLane="1" toLane="1" via=":n14_11_0" tl="n14" linkIndex="11" dir="l" state="o"/>
    <connection from="n04ton15" to="n15ton14" fromLane="1" toLane="1" via=":n15_4_0" tl="n15" linkIndex="4" dir="r" state="o"/>
    <connection from="n04ton15" to="n15ton25" fromLane="1" toLane="1" via=":n15_5_0" tl="n15" linkIndex="5" dir="s" state="o"/>
    <connection from="n10ton01" to="n01ton11" fromLane="1" toLane="1" via=":n01_4_0" tl="n01" linkIndex="4" dir="r" state="o"/>
    <connection from="n10ton01" to="n01ton02" fromLane="1" toLane="1" via=":n01_5_0" tl="n01" linkIndex="5" dir="s" state="o"/>
    <connection from="n10ton11" to="n11ton21" fromLane="1" toLane="1" via=":n11_6_0" tl="n11" linkIndex="6" dir="r" state="o"/>
    <connection from="n10ton11" to="n11ton12" fromLane="1" toLane="1" via=":n11_7_0" tl="n11" linkIndex="7" dir="s" state="o"/>
    <connection from="n10ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_8_0" tl="n11" linkIndex="8" dir="l" state="o"/>
    <connection from="n10ton20" to="n20ton30" fromLane="1" toLane="1" via=":n20_4_0" tl="n20" linkIndex="4" dir="s" state="o"/>
    <connection from="n10ton20" to="n20ton21" fromLane="1" toLane="1" via=":n20_5_0" tl="n20" linkIndex="5" dir="l" state="o"/>
    <connection from="n11ton01" to="n01ton02" fromLane="1" toLane="1" via=":n01_2_0" tl="n01" linkIndex="2" dir="r" state="o"/>
    <connection from="n11ton01" to="n01ton10" fromLane="1" toLane="1" via=":n01_3_0" tl="n01" linkIndex="3" dir="l" state="o"/>
    <connection from="n11ton10" to="n10ton01" fromLane="1" toLane="1" via=":n10_0_0" tl="n10" linkIndex="0" dir="r" state="o"/>
    <connection from="n11ton10" to="n10ton20" fromLane="1" toLane="1" via=":n10_1_0" tl="n10" linkIndex="1" dir="l" state="o"/>
    <connection from="n11ton12" to="n12ton22" fromLane="1" toLane="1" via=":n12_6_0" tl="n12" linkIndex="6" dir="r" state="o"/>
    <connection from="n11ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_7_0" tl="n12" linkIndex="7" dir="s" state="o"/>
    <connection from="n11ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_8_0" tl="n12" linkIndex="8" dir="l" state="o"/>
    <connection from="n11ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_9_0" tl="n21" linkIndex="9" dir="r" state="o"/>
    <connection from="n11ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_10_0" tl="n21" linkIndex="10" dir="s" state="o"/>
    <connection from="n11ton21" to="n21ton22" fromLane="1" toLane="1" via=":n21_11_0" tl="n21" linkIndex="11" dir="l" state="o"/>
    <connection from="n12ton02" to="n02ton03" fromLane="1" toLane="1" via=":n02_2_0" tl="n02" linkIndex="2" dir="r" state="o"/>
    <connection from="n12ton02" to="n02ton01" fromLane="1" toLane="1" via=":n02_3_0" tl="n02" linkIndex="3" dir="l" state="o"/>
    <connection from="n12ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="o"/>
    <connection from="n12ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="o"/>
    <connection from="n12ton11" to="n11ton21" fromLane="1" toLane="1" via=":n11_2_0" tl="n11" linkIndex="2" dir="l" state="o"/>
    <connection from="n12ton13" to="n13ton23" fromLane="1" toLane="1" via=":n13_6_0" tl="n13" linkIndex="6" dir="r" state="o"/>
    <connection from="n12ton13" to="n13ton14" fromLane="1" toLane="1" via=":n13_7_0" tl="n13" linkIndex="7" dir="s" state="o"/>
    <connection from="n12ton13" to="n13ton03" fromLane="1" toLane="1" via=":n13_8_0" tl="n13" linkIndex="8" dir="l" state="o"/>
    <connection from="n12ton22" to="n22ton21" fromLane="1" toLane="1" via=":n22_9_0" tl="n22" linkIndex="9" dir="r" state="o"/>
    <connection from="n12ton22" to="n22ton32" fromLane="1" toLane="1" via=":n22_10_0" tl="n22" linkIndex="10" dir="s" state="o"/>
    <connection from="n12ton22" to="n22ton23" fromLane="1" toLane="1" via=":n22_11_0" tl="n22" linkIndex="11" dir="l" state="o"/>
    <connection from="n13ton03" to="n03ton04" fromLane="1" toLane="1" via=":n03_2_0" tl="n03" linkIndex="2" dir="r" state="o"/>
    <connection from="n13ton03" to="n03ton02" fromLane="1" toLane="1" via=":n03_3_0" tl="n03" linkIndex="3" dir="l" state="o"/>
    <connection from="n13ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_0_0" tl="n12" linkIndex="0" dir="r" state="o"/>
    <connection from="n13ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_1_0" tl="n12" linkIndex="1" dir="s" state="o"/>
    <connection from="n13ton12" to="n12ton22" fromLane="1" toLane="1" via=":n12_2_0" tl="n12" linkIndex="2" dir="l" state="o"/>
    <connection from="n13ton14" to="n14ton24" fromLane="1" toLane="1" via=":n14_6_0" tl="n14" linkIndex="6" dir="r" state="o"/>
    <connection from="n13ton14" to="n14ton15" fromLane="1" toLane="1" via=":n14_7_0" tl="n14" linkIndex="7" dir="s" state="o"/>
    <connection from="n13ton14" to="n14ton04" fromLane="1" toLane="1" via=":n14_8_0" tl="n14" linkIndex="8" dir="l" state="o"/>
    <connection from="n13ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_9_0" tl="n23" linkIndex="9" dir="r" state="o"/>
    <connection from="n13ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_10_0" tl="n23" linkIndex="10" dir="s" state="o"/>
    <connection from="n13ton23" to="n23ton24" fromLane="1" toLane="1" via=":n23_11_0" tl="n23" linkIndex="11" dir="l" state="o"/>
    <connection from="n14ton04" to="n04ton15" fromLane="1" toLane="1" via=":n04_2_0" tl="n04" linkIndex="2" dir="r" state="o"/>
    <connection from="n14ton04" to="n04ton03" fromLane="1" toLane="1" via=":n04_3_0" tl="n04" linkIndex="3" dir="l" state="o"/>
    <connection from="n14ton13" to="n13ton03" fromLane="1" toLane="1" via=":n13_0_0" tl="n13" linkIndex="0" dir="r" state="o"/>
    <connection from="n14ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_1_0" tl="n13" linkIndex="1" dir="s" state="o"/>
    <connection from="n14ton13" to="n13ton23" fromLane="1" toLane="1" via=":n13_2_0" tl="n13" linkIndex="2" dir="l" state="o"/>
    <connection from="n14ton15" to="n15ton25" fromLane="1" toLane="1" via=":n15_2_0" tl="n15" linkIndex="2" dir="r" state="o"/>
    <connection from="n14ton15" to="n15ton04" fromLane="1" toLane="1" via=":n15_3_0" tl="n15" linkIndex="3" dir="l" state="o"/>
    <connection from="n14ton24" to="n24ton23" fromLane="1" toLane="1" via=":n24_9_0" tl="n24" linkIndex="9" dir="r" state="o"/>
    <connection from="n14ton24" to="n24ton34" fromLane="1" toLane="1" via=":n24_10_0" tl="n24" linkIndex="10" dir="s" state="o"/>
    <connection from="n14ton24" to="n24ton25" fromLane="1" toLane="1" via=":n24_11_0" tl="n24" linkIndex="11" dir="l" state="o"/>
    <connection from="n15ton04" to="n04ton03" fromLane="1" toLane="1" via=":n04_0_0" tl="n04" linkIndex="0" dir="s" state="o"/>
    <connection from="n15ton04" to="n04ton14" fromLane="1" toLane="1" via=":n04_1_0" tl="n04" linkIndex="1" dir="l" state="o"/>
    <connection from="n15ton14" to="n14ton04" fromLane="1" toLane="1" via=":n14_0_0" tl="n14" linkIndex="0" dir="r" state="o"/>
    <connection from="n15ton14" to="n14ton13" fromLane="1" toLane="1" via=":n14_1_0" tl="n14" linkIndex="1" dir="s" state="o"/>
    <connection from="n15ton14" to="n14ton24" fromLane="1" toLane="1" via=":n14_2_0" tl="n14" linkIndex="2" dir="l" state="o"/>
    <connection from="n15ton25" to="n25ton24" fromLane="1" toLane="1" via=":n25_4_0" tl="n25" linkIndex="4" dir="r" state="o"/>
    <connection from="n15ton25" to="n25ton35" fromLane="1" toLane="1" via=":n25_5_0" tl="n25" linkIndex="5" dir="s" state="o"/>
    <connection from="n20ton10" to="n10ton11" fromLane="1" toLane="1" via=":n10_2_0" tl="n10" linkIndex="2" dir="r" state="o"/>
    <connection from="n20ton10" to="n10ton01" fromLane="1" toLane="1" via=":n10_3_0" tl="n10" linkIndex="3" dir="s" state="o"/>
    <connection from="n20ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_6_0" tl="n21" linkIndex="6" dir="r" state="o"/>
    <connection from="n20ton21" to="n21ton22" fromLane="1" toLane="1" via=":n21_7_0" tl="n21" linkIndex="7" dir="s" state="o"/>
    <connection from="n20ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_8_0" tl="n21" linkIndex="8" dir="l" state="o"/>
    <connection from="n20ton30" to="n30ton40" fromLane="1" toLane="1" via=":n30_4_0" tl="n30" linkIndex="4" dir="s" state="o"/>
    <connection from="n20ton30" to="n30ton31" fromLane="1" toLane="1" via=":n30_5_0" tl="n30" linkIndex="5" dir="l" state="o"/>
    <connection from="n21ton11" to="n11ton12" fromLane="1" toLane="1" via=":n11_3_0" tl="n11" linkIndex="3" dir="r" state="o"/>
    <connection from="n21ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_4_0" tl="n11" linkIndex="4" dir="s" state="o"/>
    <connection from="n21ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_5_0" tl="n11" linkIndex="5" dir="l" state="o"/>
    <connection from="n21ton20" to="n20ton10" fromLane="1" toLane="1" via=":n20_0_0" tl="n20" linkIndex="0" dir="r" state="o"/>
    <connection from="n21ton20" to="n20ton30" fromLane="1" toLane="1" via=":n20_1_0" tl="n20" linkIndex="1" dir="l" state="o"/>
    <connection from="n21ton22" to="n22ton32" fromLane="1" toLane="1" via=":n22_6_0" tl="n22" linkIndex="6" dir="r" state="o"/>
    <connection from="n21ton22" to="n22ton23" fromLane="1" toLane="1" via=":n22_7_0" tl="n22" linkIndex="7" dir="s" state="o"/>
    <connection from="n21ton22" to="n22ton12" fromLane="1" toLane="1" via=":n22_8_0" tl="n22" linkIndex="8" dir="l" state="o"/>
    <connection from="n21ton31" to="n31ton30" fromLane="1" toLane="1" via=":n31_9_0" tl="n31" linkIndex="9" dir="r" state="o"/>
    <connection from="n21ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_10_0" tl="n31" linkIndex="10" dir="s" state="o"/>
    <connection from="n21ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_11_0" tl="n31" linkIndex="11" dir="l" state="o"/>
    <connection from="n22ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_3_0" tl="n12" linkIndex="3" dir="r" state="o"/>
    <connection from="n22ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_4_0" tl="n12" linkIndex="4" dir="s" state="o"/>
    <connection from="n22ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_5_0" tl="n12" linkIndex="5" dir="l" state="o"/>
    <connection from="n22ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_0_0" tl="n21" linkIndex="0" dir="r" state="o"/>
    <connection from="n22ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_1_0" tl="n21" linkIndex="1" dir="s" state="o"/>
    <connection from="n22ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_2_0" tl="n21" linkIndex="2" dir="l" state="o"/>
    <connection from="n22ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_6_0" tl="n23" linkIndex="6" dir="r" state="o"/>
    <connection from="n22ton23" to="n23ton24" fromLane="1" toLane="1" via=":n23_7_0" tl="n23" linkIndex="7" dir="s" state="o"/>
    <connection from="n22ton23" to="n23ton13" fromLane="1" toLane="1" via=":n23_8_0" tl="n23" linkIndex="8" dir="l" state="o"/>
    <connection from="n22ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_9_0" tl="n32" linkIndex="9" dir="r" state="o"/>
    <connection from="n22ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_10_0" tl="n32" linkIndex="10" dir="s" state="o"/>
    <connection from="n22ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_11_0" tl="n32" linkIndex="11" dir="l" state="o"/>
    <connection from="n23ton13" to="n13ton14" fromLane="1" toLane="1" via=":n13_3_0" tl="n13" linkIndex="3" dir="r" state="o"/>
    <connection from="n23ton13" to="n13ton03" fromLane="1" toLane="1" via=":n13_4_0" tl="n13" linkIndex="4" dir="s" state="o"/>
    <connection from="n23ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_5_0" tl="n13" linkIndex="5" dir="l" state="o"/>
    <connection from="n23ton22" to="n22ton12" fromLane="1" toLane="1" via=":n22_0_0" tl="n22" linkIndex="0" dir="r" state="o"/>
    <connection from="n23ton22" to="n22ton21" fromLane="1" toLane="1" via=":n22_1_0" tl="n22" linkIndex="1" dir="s" state="o"/>
    <connection from="n23ton22" to="n22ton32" fromLane="1" toLane="1" via=":n22_2_0" tl="n22" linkIndex="2" dir="l" state="o"/>
    <connection from="n23ton24" to="n24ton34" fromLane="1" toLane="1" via=":n24_6_0" tl="n24" linkIndex="6" dir="r" state="o"/>
    <connection from="n23ton24" to="n24ton25" fromLane="1" toLane="1" via=":n24_7_0" tl="n24" linkIndex="7" dir="s" state="o"/>
    <connection from="n23ton24" to="n24ton14" fromLane="1" toLane="1" via=":n24_8_0" tl="n24" linkIndex="8" dir="l" state="o"/>
    <connection from="n23ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_9_0" tl="n33" linkIndex="9" dir="r" state="o"/>
    <connection from="n23ton33" to="n33ton43" fromLane="1" toLane="1" via=":n33_10_0" tl="n33" linkIndex="10" dir="s" state="o"/>
    <connection from="n23ton33" to="n33ton34" fromLane="1" toLane="1" via=":n33_11_0" tl="n33" linkIndex="11" dir="l" state="o"/>
    <connection from="n24ton14" to="n14ton15" fromLane="1" toLane="1" via=":n14_3_0" tl="n14" linkIndex="3" dir="r" state="o"/>
    <connection from="n24ton14" to="n14ton04" fromLane="1" toLane="1" via=":n14_4_0" tl="n14" linkIndex="4" dir="s" state="o"/>
    <connection from="n24ton14" to="n14ton13" fromLane="1" toLane="1" via=":n14_5_0" tl="n14" linkIndex="5" dir="l" state="o"/>
    <connection from="n24ton23" to="n23ton13" fromLane="1" toLane="1" via=":n23_0_0" tl="n23" linkIndex="0" dir="r" state="o"/>
    <connection from="n24ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_1_0" tl="n23" linkIndex="1" dir="s" state="o"/>
    <connection from="n24ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_2_0" tl="n23" linkIndex="2" dir="l" state="o"/>
    <connection from="n24ton25" to="n25ton35" fromLane="1" toLane="1" via=":n25_2_0" tl="n25" linkIndex="2" dir="r" state="o"/>
    <connection from="n24ton25" to="n25ton15" fromLane="1" toLane="1" via=":n25_3_0" tl="n25" linkIndex="3" dir="l" state="o"/>
    <connection from="n24ton34" to="n34ton33" fromLane="1" toLane="1" via=":n34_9_0" tl="n34" linkIndex="9" dir="r" state="o"/>
    <connection from="n24ton34" to="n34ton44" fromLane="1" toLane="1" via=":n34_10_0" tl="n34" linkIndex="10" dir="s" state="o"/>
    <connection from="n24ton34" to="n34ton35" fromLane="1" toLane="1" via=":n34_11_0" tl="n34" linkIndex="11" dir="l" state="o"/>
    <connection from="n25ton15" to="n15ton04" fromLane="1" toLane="1" via=":n15_0_0" tl="n15" linkIndex="0" dir="s" state="o"/>
    <connection from="n25ton15" to="n15ton14" fromLane="1" toLane="1" via=":n15_1_0" tl="n15" linkIndex="1" dir="l" state="o"/>
    <connection from="n25ton24" to="n24ton14" fromLane="1" toLane="1" via=":n24_0_0" tl="n24" linkIndex="0" dir="r" state="o"/>
    <connection from="n25ton24" to="n24ton23" fromLane="1" toLane="1" via=":n24_1_0" tl="n24" linkIndex="1" dir="s" state="o"/>
    <connection from="n25ton24" to="n24ton34" fromLane="1" toLane="1" via=":n24_2_0" tl="n24" linkIndex="2" dir="l" state="o"/>
    <connection from="n25ton35" to="n35ton34" fromLane="1" toLane="1" via=":n35_4_0" tl="n35" linkIndex="4" dir="r" state="o"/>
    <connection from="n25ton35" to="n35ton45" fromLane="1" toLane="1" via=":n35_5_0" tl="n35" linkIndex="5" dir="s" state="o"/>
    <connection from="n30ton20" to="n20ton21" fromLane="1" toLane="1" via=":n20_2_0" tl="n20" linkIndex="2" dir="r" state="o"/>
    <connection from="n30ton20" to="n20ton10" fromLane="1" toLane="1" via=":n20_3_0" tl="n20" linkIndex="3" dir="s" state="o"/>
    <connection from="n30ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_6_0" tl="n31" linkIndex="6" dir="r" state="o"/>
    <connection from="n30ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_7_0" tl="n31" linkIndex="7" dir="s" state="o"/>
    <connection from="n30ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_8_0" tl="n31" linkIndex="8" dir="l" state="o"/>
    <connection from="n30ton40" to="n40ton51" fromLane="1" toLane="1" via=":n40_4_0" tl="n40" linkIndex="4" dir="s" state="o"/>
    <connection from="n30ton40" to="n40ton41" fromLane="1" toLane="1" via=":n40_5_0" tl="n40" linkIndex="5" dir="l" state="o"/>
    <connection from="n31ton21" to="n21ton22" fromLane="1" toLane="1" via=":n21_3_0" tl="n21" linkIndex="3" dir="r" state="o"/>
    <connection from="n31ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_4_0" tl="n21" linkIndex="4" dir="s" state="o"/>
    <connection from="n31ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_5_0" tl="n21" linkIndex="5" dir="l" state="o"/>
    <connection from="n31ton30" to="n30ton20" fromLane="1" toLane="1" via=":n30_0_0" tl="n30" linkIndex="0" dir="r" state="o"/>
    <connection from="n31ton30" to="n30ton40" fromLane="1" toLane="1" via=":n30_1_0" tl="n30" linkIndex="1" dir="l" state="o"/>
    <connection from="n31ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_6_0" tl="n32" linkIndex="6" dir="r" state="o"/>
    <connection from="n31ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_7_0" tl="n32" linkIndex="7" dir="s" state="o"/>
    <connection from="n31ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_8_0" tl="n32" linkIndex="8" dir="l" state="o"/>
    <connection from="n31ton41" to="n41ton40" fromLane="1" toLane="1" via=":n41_9_0" tl="n41" linkIndex="9" dir="r" state="o"/>
    <connection from="n31ton41" to="n41ton51" fromLane="1" toLane="1" via=":n41_10_0" tl="n41" linkIndex="10" dir="s" state="o"/>
    <connection from="n31ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_11_0" tl="n41" linkIndex="11" dir="l" state="o"/>
    <connection from="n32ton22" to="n22ton23" fromLane="1" toLane="1" via=":n22_3_0" tl="n22" linkIndex="3" dir="r" state="o"/>
    <connection from="n32ton22" to="n22ton12" fromLane="1" toLane="1" via=":n22_4_0" tl="n22" linkIndex="4" dir="s" state="o"/>
    <connection from="n32ton22" to="n22ton21" fromLane="1" toLane="1" via=":n22_5_0" tl="n22" linkIndex="5" dir="l" state="o"/>
    <connection from="n32ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_0_0" tl="n31" linkIndex="0" dir="r" state="o"/>
    <connection from="n32ton31" to="n31ton30" fromLane="1" toLane="1" via=":n31_1_0" tl="n31" linkIndex="1" dir="s" state="o"/>
    <connection from="n32ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_2_0" tl="n31" linkIndex="2" dir="l" state="o"/>
    <connection from="n32ton33" to="n33ton43" fromLane="1" toLane="1" via=":n33_6_0" tl="n33" linkIndex="6" dir="r" state="o"/>
    <connection from="n32ton33" to="n33ton34" fromLane="1" toLane="1" via=":n33_7_0" tl="n33" linkIndex="7" dir="s" state="o"/>
    <connection from="n32ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_8_0" tl="n33" linkIndex="8" dir="l" state="o"/>
    <connection from="n32ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_9_0" tl="n42" linkIndex="9" dir="r" state="o"/>
    <connection from="n32ton42" to="n42ton52" fromLane="1" toLane="1" via=":n42_10_0" tl="n42" linkIndex="10" dir="s" state="o"/>
    <connection from="n32ton42" to="n42ton43" fromLane="1" toLane="1" via=":n42_11_0" tl="n42" linkIndex="11" dir="l" state="o"/>
    <connection from="n33ton23" to="n23ton24" fromLane="1" toLane="1" via=":n23_3_0" tl="n23" linkIndex="3" dir="r" state="o"/>
    <connection from="n33ton23" to="n23ton13" fromLane="1" toLane="1" via=":n23_4_0" tl="n23" linkIndex="4" dir="s" state="o"/>
    <connection from="n33ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_5_0" tl="n23" linkIndex="5" dir="l" state="o"/>
    <connection from="n33ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_0_0" tl="n32" linkIndex="0" dir="r" state="o"/>
    <connection from="n33ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_1_0" tl="n32" linkIndex="1" dir="s" state="o"/>
    <connection from="n33ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_2_0" tl="n32" linkIndex="2" dir="l" state="o"/>
    <connection from="n33ton34" to="n34ton44" fromLane="1" toLane="1" via=":n34_6_0" tl="n34" linkIndex="6" dir="r" state="o"/>
    <connection from="n33ton34" to="n34ton35" fromLane="1" toLane="1" via=":n34_7_0" tl="n34" linkIndex="7" dir="s" state="o"/>
    <connection from="n33ton34" to="n34ton24" fromLane="1" toLane="1" via=":n34_8_0" tl="n34" linkIndex="8" dir="l" state="o"/>
    <connection from="n33ton43" to="n43ton42" fromLane="1" toLane="1" via=":n43_9_0" tl="n43" linkIndex="9" dir="r" state="o"/>
    <connection from="n33ton43" to="n43ton53" fromLane="1" toLane="1" via=":n43_10_0" tl="n43" linkIndex="10" dir="s" state="o"/>
    <connection from="n33ton43" to="n43ton44" fromLane="1" toLane="1" via=":n43_11_0" tl="n43" linkIndex="11" dir="l" state="o"/>
    <connection from="n34ton24" to="n24ton25" fromLane="1" toLane="1" via=":n24_3_0" tl="n24" linkIndex="3" dir="r" state="o"/>
    <connection from="n34ton24" to="n24ton14" fromLane="1" toLane="1" via=":n24_4_0" tl="n24" linkIndex="4" dir="s" state="o"/>
    <connection from="n34ton24" to="n24ton23" fromLane="1" toLane="1" via=":n24_5_0" tl="n24" linkIndex="5" dir="l" state="o"/>
    <connection from="n34ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_0_0" tl="n33" linkIndex="0" dir="r" state="o"/>
    <connection from="n34ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_1_0" tl="n33" linkIndex="1" dir="s" state="o"/>
    <connection from="n34ton33" to="n33ton43" fromLane="1" toLane="1" via=":n33_2_0" tl="n33" linkIndex="2" dir="l" state="o"/>
    <connection from="n34ton35" to="n35ton45" fromLane="1" toLane="1" via=":n35_2_0" tl="n35" linkIndex="2" dir="r" state="o"/>
    <connection from="n34ton35" to="n35ton25" fromLane="1" toLane="1" via=":n35_3_0" tl="n35" linkIndex="3" dir="l" state="o"/>
    <connection from="n34ton44" to="n44ton43" fromLane="1" toLane="1" via=":n44_9_0" tl="n44" linkIndex="9" dir="r" state="o"/>
    <connection from="n34ton44" to="n44ton54" fromLane="1" toLane="1" via=":n44_10_0" tl="n44" linkIndex="10" dir="s" state="o"/>
    <connection from="n34ton44" to="n44ton45" fromLane="1" toLane="1" via=":n44_11_0" tl="n44" linkIndex="11" dir="l" state="o"/>
    <connection from="n35ton25" to="n25ton15" fromLane="1" toLane="1" via=":n25_0_0" tl="n25" linkIndex="0" dir="s" state="o"/>
    <connection from="n35ton25" to="n25ton24" fromLane="1" toLane="1" via=":n25_1_0" tl="n25" linkIndex="1" dir="l" state="o"/>
    <connection from="n35ton34" to="n34ton24" fromLane="1" toLane="1" via=":n34_0_0" tl="n34" linkIndex="0" dir="r" state="o"/>
    <connection from="n35ton34" to="n34ton33" fromLane="1" toLane="1" via=":n34_1_0" tl="n34" linkIndex="1" dir="s" state="o"/>
    <connection from="n35ton34" to="n34ton44" fromLane="1" toLane="1" via=":n34_2_0" tl="n34" linkIndex="2" dir="l" state="o"/>
    <connection from="n35ton45" to="n45ton44" fromLane="1" toLane="1" via=":n45_4_0" tl="n45" linkIndex="4" dir="r" state="o"/>
    <connection from="n35ton45" to="n45ton54" fromLane="1" toLane="1" via=":n45_5_0" tl="n45" linkIndex="5" dir="s" state="o"/>
    <connection from="n40ton30" to="n30ton31" fromLane="1" toLane="1" via=":n30_2_0" tl="n30" linkIndex="2" dir="r" state="o"/>
    <connection from="n40ton30" to="n30ton20" fromLane="1" toLane="1" via=":n30_3_0" tl="n30" linkIndex="3" dir="s" state="o"/>
    <connection from="n40ton41" to="n41ton51" fromLane="1" toLane="1" via=":n41_6_0" tl="n41" linkIndex="6" dir="r" state="o"/>
    <connection from="n40ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_7_0" tl="n41" linkIndex="7" dir="s" state="o"/>
    <connection from="n40ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_8_0" tl="n41" linkIndex="8" dir="l" state="o"/>
    <connection from="n40ton51" to="n51ton52" fromLane="1" toLane="1" via=":n51_2_0" tl="n51" linkIndex="2" dir="s" state="o"/>
    <connection from="n40ton51" to="n51ton41" fromLane="1" toLane="1" via=":n51_3_0" tl="n51" linkIndex="3" dir="l" state="o"/>
    <connection from="n41ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_3_0" tl="n31" linkIndex="3" dir="r" state="o"/>
    <connection from="n41ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_4_0" tl="n31" linkIndex="4" dir="s" state="o"/>
    <connection from="n41ton31" to="n31ton30" fromLane="1" toLane="1" via=":n31_5_0" tl="n31" linkIndex="5" dir="l" state="o"/>
    <connection from="n41ton40" to="n40ton30" fromLane="1" toLane="1" via=":n40_0_0" tl="n40" linkIndex="0" dir="r" state="o"/>
    <connection from="n41ton40" to="n40ton51" fromLane="1" toLane="1" via=":n40_1_0" tl="n40" linkIndex="1" dir="l" state="o"/>
    <connection from="n41ton42" to="n42ton52" fromLane="1" toLane="1" via=":n42_6_0" tl="n42" linkIndex="6" dir="r" state="o"/>
    <connection from="n41ton42" to="n42ton43" fromLane="1" toLane="1" via=":n42_7_0" tl="n42" linkIndex="7" dir="s" state="o"/>
    <connection from="n41ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_8_0" tl="n42" linkIndex="8" dir="l" state="o"/>
    <connection from="n41ton51" to="n51ton40" fromLane="1" toLane="1" via=":n51_4_0" tl="n51" linkIndex="4" dir="r" state="o"/>
    <connection from="n41ton51" to="n51ton52" fromLane="1" toLane="1" via=":n51_5_0" tl="n51" linkIndex="5" dir="l" state="o"/>
    <connection from="n42ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_3_0" tl="n32" linkIndex="3" dir="r" state="o"/>
    <connection from="n42ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_4_0" tl="n32" linkIndex="4" dir="s" state="o"/>
    <connection from="n42ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_5_0" tl="n32" linkIndex="5" dir="l" state="o"/>
    <connection from="n42ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_0_0" tl="n41" linkIndex="0" dir="r" state="o"/>
    <connection from="n42ton41" to="n41ton40" fromLane="1" toLane="1" via=":n41_1_0" tl="n41" linkIndex="1" dir="s" state="o"/>
    <connection from="n42ton41" to="n41ton51" fromLane="1" toLane="1" via=":n41_2_0" tl="n41" linkIndex="2" dir="l" state="o"/>
    <connection from="n42ton43" to="n43ton53" fromLane="1" toLane="1" via=":n43_6_0" tl="n43" linkIndex="6" dir="r" state="o"/>
    <connection from="n42ton43" to="n43ton44" fromLane="1" toLane="1" via=":n43_7_0" tl="n43" linkIndex="7" dir="s" state="o"/>
    <connection from="n42ton43" to="n43ton33" fromLane="1" toLane="1" via=":n43_8_0" tl="n43" linkIndex="8" dir="l" state="o"/>
    <connection from="n42ton52" to="n52ton51" fromLane="1" toLane="1" via=":n52_4_0" tl="n52" linkIndex="4" dir="r" state="o"/>
    <connection from="n42ton52" to="n52ton53" fromLane="1" toLane="1" via=":n52_5_0" tl="n52" linkIndex="5" dir="l" state="o"/>
    <connection from="n43ton33" to="n33ton34" fromLane="1" toLane="1" via=":n33_3_0" tl="n33" linkIndex="3" dir="r" state="o"/>
    <connection from="n43ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_4_0" tl="n33" linkIndex="4" dir="s" state="o"/>
    <connection from="n43ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_5_0" tl="n33" linkIndex="5" dir="l" state="o"/>
    <connection from="n43ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_0_0" tl="n42" linkIndex="0" dir="r" state="o"/>
    <connection from="n43ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_1_0" tl="n42" linkIndex="1" dir="s" state="o"/>
    <connection from="n43ton42" to="n42ton52" fromLane="1" toLane="1" via=":n42_2_0" tl="n42" linkIndex="2" dir="l" state="o"/>
    <connection from="n43ton44" to="n44ton54" fromLane="1" toLane="1" via=":n44_6_0" tl="n44" linkIndex="6" dir="r" state="o"/>
    <connection from="n43ton44" to="n44ton45" fromLane="1" toLane="1" via=":n44_7_0" tl="n44" linkIndex="7" dir="s" state="o"/>
    <connection from="n43ton44" to="n44ton34" fromLane="1" toLane="1" via=":n44_8_0" tl="n44" linkIndex="8" dir="l" state="o"/>
    <connection from="n43ton53" to="n53ton52" fromLane="1" toLane="1" via=":n53_4_0" tl="n53" linkIndex="4" dir="r" state="o"/>
    <connection from="n43ton53" to="n53ton54" fromLane="1" toLane="1" via=":n53_5_0" tl="n53" linkIndex="5" dir="l" state="o"/>
    <connection from="n44ton34" to="n34ton35" fromLane="1" toLane="1" via=":n34_3_0" tl="n34" linkIndex="3" dir="r" state="o"/>
    <connection from="n44ton34" to="n34ton24" fromLane="1" toLane="1" via=":n34_4_0" tl="n34" linkIndex="4" dir="s" state="o"/>
    <connection from="n44ton34" to="n34ton33" fromLane="1" toLane="1" via=":n34_5_0" tl="n34" linkIndex="5" dir="l" state="o"/>
    <connection from="n44ton43" to="n43ton33" fromLane="1" toLane="1" via=":n43_0_0" tl="n43" linkIndex="0" dir="r" state="o"/>
    <connection from="n44ton43" to="n43ton42" fromLane="1" toLane="1" via=":n43_1_0" tl="n43" linkIndex="1" dir="s" state="o"/>
    <connection from="n44ton43" to="n43ton53" fromLane="1" toLane="1" via=":n43_2_0" tl="n43" linkIndex="2" dir="l" state="o"/>
    <connection from="n44ton45" to="n45ton54" fromLane="1" toLane="1" via=":n45_2_0" tl="n45" linkIndex="2" dir="r" state="o"/>
    <connection from="n44ton45" to="n45ton35" fromLane="1" toLane="1" via=":n45_3_0" tl="n45" linkIndex="3" dir="l" state="o"/>
    <connection from="n44ton54" to="n54ton53" fromLane="1" toLane="1" via=":n54_4_0" tl="n54" linkIndex="4" dir="r" state="o"/>
    <connection from="n44ton54" to="n54ton45" fromLane="1" toLane="1" via=":n54_5_0" tl="n54" linkIndex="5" dir="l" state="o"/>
    <connection from="n45ton35" to="n35ton25" fromLane="1" toLane="1" via=":n35_0_0" tl="n35" linkIndex="0" dir="s" state="o"/>
    <connection from="n45ton35" to="n35ton34" fromLane="1" toLane="1" via=":n35_1_0" tl="n35" linkIndex="1" dir="l" state="o"/>
    <connection from="n45ton44" to="n44ton34" fromLane="1" toLane="1" via=":n44_0_0" tl="n44" linkIndex="0" dir="r" state="o"/>
    <connection from="n45ton44" to="n44ton43" fromLane="1" toLane="1" via=":n44_1_0" tl="n44" linkIndex="1" dir="s" state="o"/>
    <connection from="n45ton44" to="n44ton54" fromLane="1" toLane="1" via=":n44_2_0" tl="n44" linkIndex="2" dir="l" state="o"/>
    <connection from="n45ton54" to="n54ton44" fromLane="1" toLane="1" via=":n54_0_0" tl="n54" linkIndex="0" dir="r" state="o"/>
    <connection from="n45ton54" to="n54ton53" fromLane="1" toLane="1" via=":n54_1_0" tl="n54" linkIndex="1" dir="s" state="o"/>
    <connection from="n51ton40" to="n40ton41" fromLane="1" toLane="1" via=":n40_2_0" tl="n40" linkIndex="2" dir="r" state="o"/>
    <connection from="n51ton40" to="n40ton30" fromLane="1" toLane="1" via=":n40_3_0" tl="n40" linkIndex="3" dir="s" state="o"/>
    <connection from="n51ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_3_0" tl="n41" linkIndex="3" dir="r" state="o"/>
    <connection from="n51ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_4_0" tl="n41" linkIndex="4" dir="s" state="o"/>
    <connection from="n51ton41" to="n41ton40" fromLane="1" toLane="1" via=":n41_5_0" tl="n41" linkIndex="5" dir="l" state="o"/>
    <connection from="n51ton52" to="n52ton53" fromLane="1" toLane="1" via=":n52_2_0" tl="n52" linkIndex="2" dir="s" state="o"/>
    <connection from="n51ton52" to="n52ton42" fromLane="1" toLane="1" via=":n52_3_0" tl="n52" linkIndex="3" dir="l" state="o"/>
    <connection from="n52ton42" to="n42ton43" fromLane="1" toLane="1" via=":n42_3_0" tl="n42" linkIndex="3" dir="r" state="o"/>
    <connection from="n52ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_4_0" tl="n42" linkIndex="4" dir="s" state="o"/>
    <connection from="n52ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_5_0" tl="n42" linkIndex="5" dir="l" state="o"/>
    <connection from="n52ton51" to="n51ton41" fromLane="1" toLane="1" via=":n51_0_0" tl="n51" linkIndex="0" dir="r" state="o"/>
    <connection from="n52ton51" to="n51ton40" fromLane="1" toLane="1" via=":n51_1_0" tl="n51" linkIndex="1" dir="s" state="o"/>
    <connection from="n52ton53" to="n53ton54" fromLane="1" toLane="1" via=":n53_2_0" tl="n53" linkIndex="2" dir="s" state="o"/>
    <connection from="n52ton53" to="n53ton43" fromLane="1" toLane="1" via=":n53_3_0" tl="n53" linkIndex="3" dir="l" state="o"/>
    <connection from="n53ton43" to="n43ton44" fromLane="1" toLane="1" via=":n43_3_0" tl="n43" linkIndex="3" dir="r" state="o"/>
    <connection from="n53ton43" to="n43ton33" fromLane="1" toLane="1" via=":n43_4_0" tl="n43" linkIndex="4" dir="s" state="o"/>
    <connection from="n53ton43" to="n43ton42" fromLane="1" toLane="1" via=":n43_5_0" tl="n43" linkIndex="5" dir="l" state="o"/>
    <connection from="n53ton52" to="n52ton42" fromLane="1" toLane="1" via=":n52_0_0" tl="n52" linkIndex="0" dir="r" state="o"/>
    <connection from="n53ton52" to="n52ton51" fromLane="1" toLane="1" via=":n52_1_0" tl="n52" linkIndex="1" dir="s" state="o"/>
    <connection from="n53ton54" to="n54ton45" fromLane="1" toLane="1" via=":n54_2_0" tl="n54" linkIndex="2" dir="s" state="o"/>
    <connection from="n53ton54" to="n54ton44" fromLane="1" toLane="1" via=":n54_3_0" tl="n54" linkIndex="3" dir="l" state="o"/>
    <connection from="n54ton44" to="n44ton45" fromLane="1" toLane="1" via=":n44_3_0" tl="n44" linkIndex="3" dir="r" state="o"/>
    <connection from="n54ton44" to="n44ton34" fromLane="1" toLane="1" via=":n44_4_0" tl="n44" linkIndex="4" dir="s" state="o"/>
    <connection from="n54ton44" to="n44ton43" fromLane="1" toLane="1" via=":n44_5_0" tl="n44" linkIndex="5" dir="l" state="o"/>
    <connection from="n54ton45" to="n45ton35" fromLane="1" toLane="1" via=":n45_0_0" tl="n45" linkIndex="0" dir="s" state="o"/>
    <connection from="n54ton45" to="n45ton44" fromLane="1" toLane="1" via=":n45_1_0" tl="n45" linkIndex="1" dir="l" state="o"/>
    <connection from="n54ton53" to="n53ton43" fromLane="1" toLane="1" via=":n53_0_0" tl="n53" linkIndex="0" dir="r" state="o"/>
    <connection from="n54ton53" to="n53ton52" fromLane="1" toLane="1" via=":n53_1_0" tl="n53" linkIndex="1" dir="s" state="o"/>

    <connection from=":n01_0" to="n01ton10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n01_1" to="n01ton11" fromLane="0" toLane="1" via=":n01_6_0" dir="l" state="m"/>
    <connection from=":n01_6" to="n01ton11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n01_2" to="n01ton02" fromLane="0" toLane="1" via=":n01_7_0" dir="r" state="m"/>
    <connection from=":n01_7" to="n01ton02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n01_3" to="n01ton10" fromLane="0" toLane="1" via=":n01_8_0" dir="l" state="m"/>
    <connection from=":n01_8" to="n01ton10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n01_4" to="n01ton11" fromLane="0" toLane="1" via=":n01_9_0" dir="r" state="m"/>
    <connection from=":n01_9" to="n01ton11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n01_5" to="n01ton02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_0" to="n02ton01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n02_1" to="n02ton12" fromLane="0" toLane="1" via=":n02_6_0" dir="l" state="m"/>
    <connection from=":n02_6" to="n02ton12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n02_2" to="n02ton03" fromLane="0" toLane="1" via=":n02_7_0" dir="r" state="m"/>
    <connection from=":n02_7" to="n02ton03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_3" to="n02ton01" fromLane="0" toLane="1" via=":n02_8_0" dir="l" state="m"/>
    <connection from=":n02_8" to="n02ton01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n02_4" to="n02ton12" fromLane="0" toLane="1" via=":n02_9_0" dir="r" state="m"/>
    <connection from=":n02_9" to="n02ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_5" to="n02ton03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03_0" to="n03ton02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n03_1" to="n03ton13" fromLane="0" toLane="1" via=":n03_6_0" dir="l" state="m"/>
    <connection from=":n03_6" to="n03ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n03_2" to="n03ton04" fromLane="0" toLane="1" via=":n03_7_0" dir="r" state="m"/>
    <connection from=":n03_7" to="n03ton04" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n03_3" to="n03ton02" fromLane="0" toLane="1" via=":n03_8_0" dir="l" state="m"/>
    <connection from=":n03_8" to="n03ton02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n03_4" to="n03ton13" fromLane="0" toLane="1" via=":n03_9_0" dir="r" state="m"/>
    <connection from=":n03_9" to="n03ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n03_5" to="n03ton04" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n04_0" to="n04ton03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n04_1" to="n04ton14" fromLane="0" toLane="1" via=":n04_6_0" dir="l" state="m"/>
    <connection from=":n04_6" to="n04ton14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n04_2" to="n04ton15" fromLane="0" toLane="1" via=":n04_7_0" dir="r" state="m"/>
    <connection from=":n04_7" to="n04ton15" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n04_3" to="n04ton03" fromLane="0" toLane="1" via=":n04_8_0" dir="l" state="m"/>
    <connection from=":n04_8" to="n04ton03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n04_4" to="n04ton14" fromLane="0" toLane="1" via=":n04_9_0" dir="r" state="m"/>
    <connection from=":n04_9" to="n04ton14" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n04_5" to="n04ton15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_0" to="n10ton01" fromLane="0" toLane="1" via=":n10_6_0" dir="r" state="m"/>
    <connection from=":n10_6" to="n10ton01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n10_1" to="n10ton20" fromLane="0" toLane="1" via=":n10_7_0" dir="l" state="m"/>
    <connection from=":n10_7" to="n10ton20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n10_2" to="n10ton11" fromLane="0" toLane="1" via=":n10_8_0" dir="r" state="m"/>
    <connection from=":n10_8" to="n10ton11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n10_3" to="n10ton01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_4" to="n10ton20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n10_5" to="n10ton11" fromLane="0" toLane="1" via=":n10_9_0" dir="l" state="m"/>
    <connection from=":n10_9" to="n10ton11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n11_0" to="n11ton01" fromLane="0" toLane="1" via=":n11_12_0" dir="r" state="m"/>
    <connection from=":n11_12" to="n11ton01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_1" to="n11ton10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_2" to="n11ton21" fromLane="0" toLane="1" via=":n11_13_0" dir="l" state="m"/>
    <connection from=":n11_13" to="n11ton21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n11_3" to="n11ton12" fromLane="0" toLane="1" via=":n11_14_0" dir="r" state="m"/>
    <connection from=":n11_14" to="n11ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_4" to="n11ton01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_5" to="n11ton10" fromLane="0" toLane="1" via=":n11_15_0" dir="l" state="m"/>
    <connection from=":n11_15" to="n11ton10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n11_6" to="n11ton21" fromLane="0" toLane="1" via=":n11_16_0" dir="r" state="m"/>
    <connection from=":n11_16" to="n11ton21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_7" to="n11ton12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_8" to="n11ton01" fromLane="0" toLane="1" via=":n11_17_0" dir="l" state="m"/>
    <connection from=":n11_17" to="n11ton01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n11_9" to="n11ton10" fromLane="0" toLane="1" via=":n11_18_0" dir="r" state="m"/>
    <connection from=":n11_18" to="n11ton10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n11_10" to="n11ton21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n11_11" to="n11ton12" fromLane="0" toLane="1" via=":n11_19_0" dir="l" state="m"/>
    <connection from=":n11_19" to="n11ton12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n12_0" to="n12ton02" fromLane="0" toLane="1" via=":n12_12_0" dir="r" state="m"/>
    <connection from=":n12_12" to="n12ton02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_1" to="n12ton11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_2" to="n12ton22" fromLane="0" toLane="1" via=":n12_13_0" dir="l" state="m"/>
    <connection from=":n12_13" to="n12ton22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n12_3" to="n12ton13" fromLane="0" toLane="1" via=":n12_14_0" dir="r" state="m"/>
    <connection from=":n12_14" to="n12ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_4" to="n12ton02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_5" to="n12ton11" fromLane="0" toLane="1" via=":n12_15_0" dir="l" state="m"/>
    <connection from=":n12_15" to="n12ton11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n12_6" to="n12ton22" fromLane="0" toLane="1" via=":n12_16_0" dir="r" state="m"/>
    <connection from=":n12_16" to="n12ton22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_7" to="n12ton13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_8" to="n12ton02" fromLane="0" toLane="1" via=":n12_17_0" dir="l" state="m"/>
    <connection from=":n12_17" to="n12ton02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n12_9" to="n12ton11" fromLane="0" toLane="1" via=":n12_18_0" dir="r" state="m"/>
    <connection from=":n12_18" to="n12ton11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_10" to="n12ton22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_11" to="n12ton13" fromLane="0" toLane="1" via=":n12_19_0" dir="l" state="m"/>
    <connection from=":n12_19" to="n12ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_0" to="n13ton03" fromLane="0" toLane="1" via=":n13_12_0" dir="r" state="m"/>
    <connection from=":n13_12" to="n13ton03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_1" to="n13ton12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_2" to="n13ton23" fromLane="0" toLane="1" via=":n13_13_0" dir="l" state="m"/>
    <connection from=":n13_13" to="n13ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_3" to="n13ton14" fromLane="0" toLane="1" via=":n13_14_0" dir="r" state="m"/>
    <connection from=":n13_14" to="n13ton14" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_4" to="n13ton03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_5" to="n13ton12" fromLane="0" toLane="1" via=":n13_15_0" dir="l" state="m"/>
    <connection from=":n13_15" to="n13ton12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_6" to="n13ton23" fromLane="0" toLane="1" via=":n13_16_0" dir="r" state="m"/>
    <connection from=":n13_16" to="n13ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_7" to="n13ton14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_8" to="n13ton03" fromLane="0" toLane="1" via=":n13_17_0" dir="l" state="m"/>
    <connection from=":n13_17" to="n13ton03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_9" to="n13ton12" fromLane="0" toLane="1" via=":n13_18_0" dir="r" state="m"/>
    <connection from=":n13_18" to="n13ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_10" to="n13ton23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_11" to="n13ton14" fromLane="0" toLane="1" via=":n13_19_0" dir="l" state="m"/>
    <connection from=":n13_19" to="n13ton14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_0" to="n14ton04" fromLane="0" toLane="1" via=":n14_12_0" dir="r" state="m"/>
    <connection from=":n14_12" to="n14ton04" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n14_1" to="n14ton13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n14_2" to="n14ton24" fromLane="0" toLane="1" via=":n14_13_0" dir="l" state="m"/>
    <connection from=":n14_13" to="n14ton24" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_3" to="n14ton15" fromLane="0" toLane="1" via=":n14_14_0" dir="r" state="m"/>
    <connection from=":n14_14" to="n14ton15" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n14_4" to="n14ton04" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n14_5" to="n14ton13" fromLane="0" toLane="1" via=":n14_15_0" dir="l" state="m"/>
    <connection from=":n14_15" to="n14ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_6" to="n14ton24" fromLane="0" toLane="1" via=":n14_16_0" dir="r" state="m"/>
    <connection from=":n14_16" to="n14ton24" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n14_7" to="n14ton15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n14_8" to="n14ton04" fromLane="0" toLane="1" via=":n14_17_0" dir="l" state="m"/>
    <connection from=":n14_17" to="n14ton04" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_9" to="n14ton13" fromLane="0" toLane="1" via=":n14_18_0" dir="r" state="m"/>
    <connection from=":n14_18" to="n14ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n14_10" to="n14ton24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n14_11" to="n14ton15" fromLane="0" toLane="1" via=":n14_19_0" dir="l" state="m"/>
    <connection from=":n14_19" to="n14ton15" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n15_0" to="n15ton04" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n15_1" to="n15ton14" fromLane="0" toLane="1" via=":n15_6_0" dir="l" state="m"/>
    <connection from=":n15_6" to="n15ton14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n15_2" to="n15ton25" fromLane="0" toLane="1" via=":n15_7_0" dir="r" state="m"/>
    <connection from=":n15_7" to="n15ton25" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n15_3" to="n15ton04" fromLane="0" toLane="1" via=":n15_8_0" dir="l" state="m"/>
    <connection from=":n15_8" to="n15ton04" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n15_4" to="n15ton14" fromLane="0" toLane="1" via=":n15_9_0" dir="r" state="m"/>
    <connection from=":n15_9" to="n15ton14" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n15_5" to="n15ton25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_0" to="n20ton10" fromLane="0" toLane="1" via=":n20_6_0" dir="r" state="m"/>
    <connection from=":n20_6" to="n20ton10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n20_1" to="n20ton30" fromLane="0" toLane="1" via=":n20_7_0" dir="l" state="m"/>
    <connection from=":n20_7" to="n20ton30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n20_2" to="n20ton21" fromLane="0" toLane="1" via=":n20_8_0" dir="r" state="m"/>
    <connection from=":n20_8" to="n20ton21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n20_3" to="n20ton10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_4" to="n20ton30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n20_5" to="n20ton21" fromLane="0" toLane="1" via=":n20_9_0" dir="l" state="m"/>
    <connection from=":n20_9" to="n20ton21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n21_0" to="n21ton11" fromLane="0" toLane="1" via=":n21_12_0" dir="r" state="m"/>
    <connection from=":n21_12" to="n21ton11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_1" to="n21ton20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_2" to="n21ton31" fromLane="0" toLane="1" via=":n21_13_0" dir="l" state="m"/>
    <connection from=":n21_13" to="n21ton31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n21_3" to="n21ton22" fromLane="0" toLane="1" via=":n21_14_0" dir="r" state="m"/>
    <connection from=":n21_14" to="n21ton22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_4" to="n21ton11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_5" to="n21ton20" fromLane="0" toLane="1" via=":n21_15_0" dir="l" state="m"/>
    <connection from=":n21_15" to="n21ton20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n21_6" to="n21ton31" fromLane="0" toLane="1" via=":n21_16_0" dir="r" state="m"/>
    <connection from=":n21_16" to="n21ton31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_7" to="n21ton22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_8" to="n21ton11" fromLane="0" toLane="1" via=":n21_17_0" dir="l" state="m"/>
    <connection from=":n21_17" to="n21ton11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n21_9" to="n21ton20" fromLane="0" toLane="1" via=":n21_18_0" dir="r" state="m"/>
    <connection from=":n21_18" to="n21ton20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_10" to="n21ton31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_11" to="n21ton22" fromLane="0" toLane="1" via=":n21_19_0" dir="l" state="m"/>
    <connection from=":n21_19" to="n21ton22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_0" to="n22ton12" fromLane="0" toLane="1" via=":n22_12_0" dir="r" state="m"/>
    <connection from=":n22_12" to="n22ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_1" to="n22ton21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_2" to="n22ton32" fromLane="0" toLane="1" via=":n22_13_0" dir="l" state="m"/>
    <connection from=":n22_13" to="n22ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_3" to="n22ton23" fromLane="0" toLane="1" via=":n22_14_0" dir="r" state="m"/>
    <connection from=":n22_14" to="n22ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_4" to="n22ton12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_5" to="n22ton21" fromLane="0" toLane="1" via=":n22_15_0" dir="l" state="m"/>
    <connection from=":n22_15" to="n22ton21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_6" to="n22ton32" fromLane="0" toLane="1" via=":n22_16_0" dir="r" state="m"/>
    <connection from=":n22_16" to="n22ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_7" to="n22ton23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_8" to="n22ton12" fromLane="0" toLane="1" via=":n22_17_0" dir="l" state="m"/>
    <connection from=":n22_17" to="n22ton12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_9" to="n22ton21" fromLane="0" toLane="1" via=":n22_18_0" dir="r" state="m"/>
    <connection from=":n22_18" to="n22ton21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_10" to="n22ton32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_11" to="n22ton23" fromLane="0" toLane="1" via=":n22_19_0" dir="l" state="m"/>
    <connection from=":n22_19" to="n22ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_0" to="n23ton13" fromLane="0" toLane="1" via=":n23_12_0" dir="r" state="m"/>
    <connection from=":n23_12" to="n23ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_1" to="n23ton22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_2" to="n23ton33" fromLane="0" toLane="1" via=":n23_13_0" dir="l" state="m"/>
    <connection from=":n23_13" to="n23ton33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_3" to="n23ton24" fromLane="0" toLane="1" via=":n23_14_0" dir="r" state="m"/>
    <connection from=":n23_14" to="n23ton24" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_4" to="n23ton13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_5" to="n23ton22" fromLane="0" toLane="1" via=":n23_15_0" dir="l" state="m"/>
    <connection from=":n23_15" to="n23ton22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_6" to="n23ton33" fromLane="0" toLane="1" via=":n23_16_0" dir="r" state="m"/>
    <connection from=":n23_16" to="n23ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_7" to="n23ton24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_8" to="n23ton13" fromLane="0" toLane="1" via=":n23_17_0" dir="l" state="m"/>
    <connection from=":n23_17" to="n23ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_9" to="n23ton22" fromLane="0" toLane="1" via=":n23_18_0" dir="r" state="m"/>
    <connection from=":n23_18" to="n23ton22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_10" to="n23ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_11" to="n23ton24" fromLane="0" toLane="1" via=":n23_19_0" dir="l" state="m"/>
    <connection from=":n23_19" to="n23ton24" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n24_0" to="n24ton14" fromLane="0" toLane="1" via=":n24_12_0" dir="r" state="m"/>
    <connection from=":n24_12" to="n24ton14" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n24_1" to="n24ton23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n24_2" to="n24ton34" fromLane="0" toLane="1" via=":n24_13_0" dir="l" state="m"/>
    <connection from=":n24_13" to="n24ton34" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n24_3" to="n24ton25" fromLane="0" toLane="1" via=":n24_14_0" dir="r" state="m"/>
    <connection from=":n24_14" to="n24ton25" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n24_4" to="n24ton14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n24_5" to="n24ton23" fromLane="0" toLane="1" via=":n24_15_0" dir="l" state="m"/>
    <connection from=":n24_15" to="n24ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n24_6" to="n24ton34" fromLane="0" toLane="1" via=":n24_16_0" dir="r" state="m"/>
    <connection from=":n24_16" to="n24ton34" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n24_7" to="n24ton25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n24_8" to="n24ton14" fromLane="0" toLane="1" via=":n24_17_0" dir="l" state="m"/>
    <connection from=":n24_17" to="n24ton14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n24_9" to="n24ton23" fromLane="0" toLane="1" via=":n24_18_0" dir="r" state="m"/>
    <connection from=":n24_18" to="n24ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n24_10" to="n24ton34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n24_11" to="n24ton25" fromLane="0" toLane="1" via=":n24_19_0" dir="l" state="m"/>
    <connection from=":n24_19" to="n24ton25" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n25_0" to="n25ton15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n25_1" to="n25ton24" fromLane="0" toLane="1" via=":n25_6_0" dir="l" state="m"/>
    <connection from=":n25_6" to="n25ton24" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n25_2" to="n25ton35" fromLane="0" toLane="1" via=":n25_7_0" dir="r" state="m"/>
    <connection from=":n25_7" to="n25ton35" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n25_3" to="n25ton15" fromLane="0" toLane="1" via=":n25_8_0" dir="l" state="m"/>
    <connection from=":n25_8" to="n25ton15" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n25_4" to="n25ton24" fromLane="0" toLane="1" via=":n25_9_0" dir="r" state="m"/>
    <connection from=":n25_9" to="n25ton24" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n25_5" to="n25ton35" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_0" to="n30ton20" fromLane="0" toLane="1" via=":n30_6_0" dir="r" state="m"/>
    <connection from=":n30_6" to="n30ton20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n30_1" to="n30ton40" fromLane="0" toLane="1" via=":n30_7_0" dir="l" state="m"/>
    <connection from=":n30_7" to="n30ton40" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n30_2" to="n30ton31" fromLane="0" toLane="1" via=":n30_8_0" dir="r" state="m"/>
    <connection from=":n30_8" to="n30ton31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n30_3" to="n30ton20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_4" to="n30ton40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_5" to="n30ton31" fromLane="0" toLane="1" via=":n30_9_0" dir="l" state="m"/>
    <connection from=":n30_9" to="n30ton31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n31_0" to="n31ton21" fromLane="0" toLane="1" via=":n31_12_0" dir="r" state="m"/>
    <connection from=":n31_12" to="n31ton21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_1" to="n31ton30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_2" to="n31ton41" fromLane="0" toLane="1" via=":n31_13_0" dir="l" state="m"/>
    <connection from=":n31_13" to="n31ton41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n31_3" to="n31ton32" fromLane="0" toLane="1" via=":n31_14_0" dir="r" state="m"/>
    <connection from=":n31_14" to="n31ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_4" to="n31ton21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_5" to="n31ton30" fromLane="0" toLane="1" via=":n31_15_0" dir="l" state="m"/>
    <connection from=":n31_15" to="n31ton30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n31_6" to="n31ton41" fromLane="0" toLane="1" via=":n31_16_0" dir="r" state="m"/>
    <connection from=":n31_16" to="n31ton41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_7" to="n31ton32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_8" to="n31ton21" fromLane="0" toLane="1" via=":n31_17_0" dir="l" state="m"/>
    <connection from=":n31_17" to="n31ton21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n31_9" to="n31ton30" fromLane="0" toLane="1" via=":n31_18_0" dir="r" state="m"/>
    <connection from=":n31_18" to="n31ton30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_10" to="n31ton41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_11" to="n31ton32" fromLane="0" toLane="1" via=":n31_19_0" dir="l" state="m"/>
    <connection from=":n31_19" to="n31ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n32_0" to="n32ton22" fromLane="0" toLane="1" via=":n32_12_0" dir="r" state="m"/>
    <connection from=":n32_12" to="n32ton22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_1" to="n32ton31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_2" to="n32ton42" fromLane="0" toLane="1" via=":n32_13_0" dir="l" state="m"/>
    <connection from=":n32_13" to="n32ton42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n32_3" to="n32ton33" fromLane="0" toLane="1" via=":n32_14_0" dir="r" state="m"/>
    <connection from=":n32_14" to="n32ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_4" to="n32ton22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_5" to="n32ton31" fromLane="0" toLane="1" via=":n32_15_0" dir="l" state="m"/>
    <connection from=":n32_15" to="n32ton31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n32_6" to="n32ton42" fromLane="0" toLane="1" via=":n32_16_0" dir="r" state="m"/>
    <connection from=":n32_16" to="n32ton42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_7" to="n32ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_8" to="n32ton22" fromLane="0" toLane="1" via=":n32_17_0" dir="l" state="m"/>
    <connection from=":n32_17" to="n32ton22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n32_9" to="n32ton31" fromLane="0" toLane="1" via=":n32_18_0" dir="r" state="m"/>
    <connection from=":n32_18" to="n32ton31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n32_10" to="n32ton42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n32_11" to="n32ton33" fromLane="0" toLane="1" via=":n32_19_0" dir="l" state="m"/>
    <connection from=":n32_19" to="n32ton33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n33_0" to="n33ton23" fromLane="0" toLane="1" via=":n33_12_0" dir="r" state="m"/>
    <connection from=":n33_12" to="n33ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n33_1" to="n33ton32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33_2" to="n33ton43" fromLane="0" toLane="1" via=":n33_13_0" dir="l" state="m"/>
    <connection from=":n33_13" to="n33ton43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n33_3" to="n33ton34" fromLane="0" toLane="1" via=":n33_14_0" dir="r" state="m"/>
    <connection from=":n33_14" to="n33ton34" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n33_4" to="n33ton23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33_5" to="n33ton32" fromLane="0" toLane="1" via=":n33_15_0" dir="l" state="m"/>
    <connection from=":n33_15" to="n33ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n33_6" to="n33ton43" fromLane="0" toLane="1" via=":n33_16_0" dir="r" state="m"/>
    <connection from=":n33_16" to="n33ton43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n33_7" to="n33ton34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33_8" to="n33ton23" fromLane="0" toLane="1" via=":n33_17_0" dir="l" state="m"/>
    <connection from=":n33_17" to="n33ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n33_9" to="n33ton32" fromLane="0" toLane="1" via=":n33_18_0" dir="r" state="m"/>
    <connection from=":n33_18" to="n33ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n33_10" to="n33ton43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33_11" to="n33ton34" fromLane="0" toLane="1" via=":n33_19_0" dir="l" state="m"/>
    <connection from=":n33_19" to="n33ton34" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n34_0" to="n34ton24" fromLane="0" toLane="1" via=":n34_12_0" dir="r" state="m"/>
    <connection from=":n34_12" to="n34ton24" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n34_1" to="n34ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n34_2" to="n34ton44" fromLane="0" toLane="1" via=":n34_13_0" dir="l" state="m"/>
    <connection from=":n34_13" to="n34ton44" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n34_3" to="n34ton35" fromLane="0" toLane="1" via=":n34_14_0" dir="r" state="m"/>
    <connection from=":n34_14" to="n34ton35" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n34_4" to="n34ton24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n34_5" to="n34ton33" fromLane="0" toLane="1" via=":n34_15_0" dir="l" state="m"/>
    <connection from=":n34_15" to="n34ton33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n34_6" to="n34ton44" fromLane="0" toLane="1" via=":n34_16_0" dir="r" state="m"/>
    <connection from=":n34_16" to="n34ton44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n34_7" to="n34ton35" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n34_8" to="n34ton24" fromLane="0" toLane="1" via=":n34_17_0" dir="l" state="m"/>
    <connection from=":n34_17" to="n34ton24" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n34_9" to="n34ton33" fromLane="0" toLane="1" via=":n34_18_0" dir="r" state="m"/>
    <connection from=":n34_18" to="n34ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n34_10" to="n34ton44" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n34_11" to="n34ton35" fromLane="0" toLane="1" via=":n34_19_0" dir="l" state="m"/>
    <connection from=":n34_19" to="n34ton35" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n35_0" to="n35ton25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n35_1" to="n35ton34" fromLane="0" toLane="1" via=":n35_6_0" dir="l" state="m"/>
    <connection from=":n35_6" to="n35ton34" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n35_2" to="n35ton45" fromLane="0" toLane="1" via=":n35_7_0" dir="r" state="m"/>
    <connection from=":n35_7" to="n35ton45" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n35_3" to="n35ton25" fromLane="0" toLane="1" via=":n35_8_0" dir="l" state="m"/>
    <connection from=":n35_8" to="n35ton25" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n35_4" to="n35ton34" fromLane="0" toLane="1" via=":n35_9_0" dir="r" state="m"/>
    <connection from=":n35_9" to="n35ton34" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n35_5" to="n35ton45" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n40_0" to="n40ton30" fromLane="0" toLane="1" via=":n40_6_0" dir="r" state="m"/>
    <connection from=":n40_6" to="n40ton30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n40_1" to="n40ton51" fromLane="0" toLane="1" via=":n40_7_0" dir="l" state="m"/>
    <connection from=":n40_7" to="n40ton51" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n40_2" to="n40ton41" fromLane="0" toLane="1" via=":n40_8_0" dir="r" state="m"/>
    <connection from=":n40_8" to="n40ton41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n40_3" to="n40ton30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n40_4" to="n40ton51" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n40_5" to="n40ton41" fromLane="0" toLane="1" via=":n40_9_0" dir="l" state="m"/>
    <connection from=":n40_9" to="n40ton41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n41_0" to="n41ton31" fromLane="0" toLane="1" via=":n41_12_0" dir="r" state="m"/>
    <connection from=":n41_12" to="n41ton31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n41_1" to="n41ton40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_2" to="n41ton51" fromLane="0" toLane="1" via=":n41_13_0" dir="l" state="m"/>
    <connection from=":n41_13" to="n41ton51" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n41_3" to="n41ton42" fromLane="0" toLane="1" via=":n41_14_0" dir="r" state="m"/>
    <connection from=":n41_14" to="n41ton42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n41_4" to="n41ton31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_5" to="n41ton40" fromLane="0" toLane="1" via=":n41_15_0" dir="l" state="m"/>
    <connection from=":n41_15" to="n41ton40" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n41_6" to="n41ton51" fromLane="0" toLane="1" via=":n41_16_0" dir="r" state="m"/>
    <connection from=":n41_16" to="n41ton51" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n41_7" to="n41ton42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_8" to="n41ton31" fromLane="0" toLane="1" via=":n41_17_0" dir="l" state="m"/>
    <connection from=":n41_17" to="n41ton31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n41_9" to="n41ton40" fromLane="0" toLane="1" via=":n41_18_0" dir="r" state="m"/>
    <connection from=":n41_18" to="n41ton40" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n41_10" to="n41ton51" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_11" to="n41ton42" fromLane="0" toLane="1" via=":n41_19_0" dir="l" state="m"/>
    <connection from=":n41_19" to="n41ton42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_0" to="n42ton32" fromLane="0" toLane="1" via=":n42_12_0" dir="r" state="m"/>
    <connection from=":n42_12" to="n42ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_1" to="n42ton41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_2" to="n42ton52" fromLane="0" toLane="1" via=":n42_13_0" dir="l" state="m"/>
    <connection from=":n42_13" to="n42ton52" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_3" to="n42ton43" fromLane="0" toLane="1" via=":n42_14_0" dir="r" state="m"/>
    <connection from=":n42_14" to="n42ton43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_4" to="n42ton32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_5" to="n42ton41" fromLane="0" toLane="1" via=":n42_15_0" dir="l" state="m"/>
    <connection from=":n42_15" to="n42ton41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_6" to="n42ton52" fromLane="0" toLane="1" via=":n42_16_0" dir="r" state="m"/>
    <connection from=":n42_16" to="n42ton52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_7" to="n42ton43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_8" to="n42ton32" fromLane="0" toLane="1" via=":n42_17_0" dir="l" state="m"/>
    <connection from=":n42_17" to="n42ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_9" to="n42ton41" fromLane="0" toLane="1" via=":n42_18_0" dir="r" state="m"/>
    <connection from=":n42_18" to="n42ton41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_10" to="n42ton52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_11" to="n42ton43" fromLane="0" toLane="1" via=":n42_19_0" dir="l" state="m"/>
    <connection from=":n42_19" to="n42ton43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n43_0" to="n43ton33" fromLane="0" toLane="1" via=":n43_12_0" dir="r" state="m"/>
    <connection from=":n43_12" to="n43ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n43_1" to="n43ton42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_2" to="n43ton53" fromLane="0" toLane="1" via=":n43_13_0" dir="l" state="m"/>
    <connection from=":n43_13" to="n43ton53" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n43_3" to="n43ton44" fromLane="0" toLane="1" via=":n43_14_0" dir="r" state="m"/>
    <connection from=":n43_14" to="n43ton44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n43_4" to="n43ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_5" to="n43ton42" fromLane="0" toLane="1" via=":n43_15_0" dir="l" state="m"/>
    <connection from=":n43_15" to="n43ton42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n43_6" to="n43ton53" fromLane="0" toLane="1" via=":n43_16_0" dir="r" state="m"/>
    <connection from=":n43_16" to="n43ton53" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n43_7" to="n43ton44" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_8" to="n43ton33" fromLane="0" toLane="1" via=":n43_17_0" dir="l" state="m"/>
    <connection from=":n43_17" to="n43ton33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n43_9" to="n43ton42" fromLane="0" toLane="1" via=":n43_18_0" dir="r" state="m"/>
    <connection from=":n43_18" to="n43ton42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n43_10" to="n43ton53" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_11" to="n43ton44" fromLane="0" toLane="1" via=":n43_19_0" dir="l" state="m"/>
    <connection from=":n43_19" to="n43ton44" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_0" to="n44ton34" fromLane="0" toLane="1" via=":n44_12_0" dir="r" state="m"/>
    <connection from=":n44_12" to="n44ton34" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n44_1" to="n44ton43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n44_2" to="n44ton54" fromLane="0" toLane="1" via=":n44_13_0" dir="l" state="m"/>
    <connection from=":n44_13" to="n44ton54" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_3" to="n44ton45" fromLane="0" toLane="1" via=":n44_14_0" dir="r" state="m"/>
    <connection from=":n44_14" to="n44ton45" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n44_4" to="n44ton34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n44_5" to="n44ton43" fromLane="0" toLane="1" via=":n44_15_0" dir="l" state="m"/>
    <connection from=":n44_15" to="n44ton43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_6" to="n44ton54" fromLane="0" toLane="1" via=":n44_16_0" dir="r" state="m"/>
    <connection from=":n44_16" to="n44ton54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n44_7" to="n44ton45" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n44_8" to="n44ton34" fromLane="0" toLane="1" via=":n44_17_0" dir="l" state="m"/>
    <connection from=":n44_17" to="n44ton34" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_9" to="n44ton43" fromLane="0" toLane="1" via=":n44_18_0" dir="r" state="m"/>
    <connection from=":n44_18" to="n44ton43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n44_10" to="n44ton54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n44_11" to="n44ton45" fromLane="0" toLane="1" via=":n44_19_0" dir="l" state="m"/>
    <connection from=":n44_19" to="n44ton45" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n45_0" to="n45ton35" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n45_1" to="n45ton44" fromLane="0" toLane="1" via=":n45_6_0" dir="l" state="m"/>
    <connection from=":n45_6" to="n45ton44" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n45_2" to="n45ton54" fromLane="0" toLane="1" via=":n45_7_0" dir="r" state="m"/>
    <connection from=":n45_7" to="n45ton54" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n45_3" to="n45ton35" fromLane="0" toLane="1" via=":n45_8_0" dir="l" state="m"/>
    <connection from=":n45_8" to="n45ton35" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n45_4" to="n45ton44" fromLane="0" toLane="1" via=":n45_9_0" dir="r" state="m"/>
    <connection from=":n45_9" to="n45ton44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n45_5" to="n45ton54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n51_0" to="n51ton41" fromLane="0" toLane="1" via=":n51_6_0" dir="r" state="m"/>
    <connection from=":n51_6" to="n51ton41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n51_1" to="n51ton40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n51_2" to="n51ton52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n51_3" to="n51ton41" fromLane="0" toLane="1" via=":n51_7_0" dir="l" state="m"/>
    <connection from=":n51_7" to="n51ton41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n51_4" to="n51ton40" fromLane="0" toLane="1" via=":n51_8_0" dir="r" state="m"/>
    <connection from=":n51_8" to="n51ton40" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n51_5" to="n51ton52" fromLane="0" toLane="1" via=":n51_9_0" dir="l" state="m"/>
    <connection from=":n51_9" to="n51ton52" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n52_0" to="n52ton42" fromLane="0" toLane="1" via=":n52_6_0" dir="r" state="m"/>
    <connection from=":n52_6" to="n52ton42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n52_1" to="n52ton51" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n52_2" to="n52ton53" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n52_3" to="n52ton42" fromLane="0" toLane="1" via=":n52_7_0" dir="l" state="m"/>
    <connection from=":n52_7" to="n52ton42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n52_4" to="n52ton51" fromLane="0" toLane="1" via=":n52_8_0" dir="r" state="m"/>
    <connection from=":n52_8" to="n52ton51" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n52_5" to="n52ton53" fromLane="0" toLane="1" via=":n52_9_0" dir="l" state="m"/>
    <connection from=":n52_9" to="n52ton53" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n53_0" to="n53ton43" fromLane="0" toLane="1" via=":n53_6_0" dir="r" state="m"/>
    <connection from=":n53_6" to="n53ton43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n53_1" to="n53ton52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n53_2" to="n53ton54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n53_3" to="n53ton43" fromLane="0" toLane="1" via=":n53_7_0" dir="l" state="m"/>
    <connection from=":n53_7" to="n53ton43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n53_4" to="n53ton52" fromLane="0" toLane="1" via=":n53_8_0" dir="r" state="m"/>
    <connection from=":n53_8" to="n53ton52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n53_5" to="n53ton54" fromLane="0" toLane="1" via=":n53_9_0" dir="l" state="m"/>
    <connection from=":n53_9" to="n53ton54" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n54_0" to="n54ton44" fromLane="0" toLane="1" via=":n54_6_0" dir="r" state="m"/>
    <connection from=":n54_6" to="n54ton44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n54_1" to="n54ton53" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n54_2" to="n54ton45" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n54_3" to="n54ton44" fromLane="0" toLane="1" via=":n54_7_0" dir="l" state="m"/>
    <connection from=":n54_7" to="n54ton44" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n54_4" to="n54ton53" fromLane="0" toLane="1" via=":n54_8_0" dir="r" state="m"/>
    <connection from=":n54_8" to="n54ton53" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n54_5" to="n54ton45" fromLane="0" toLane="1" via=":n54_9_0" dir="l" state="m"/>
    <connection from=":n54_9" to="n54ton45" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":n01_c0" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c1" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_c2" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w0" to=":n01_c2" fromLane="0" toLane="0" tl="n01" linkIndex="8" dir="s" state="M"/>
    <connection from=":n01_w0" to="n01ton10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02ton01" to=":n01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w1" to=":n01_c0" fromLane="0" toLane="0" tl="n01" linkIndex="6" dir="s" state="M"/>
    <connection from=":n01_w1" to="n01ton02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11ton01" to=":n01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n01_w2" to=":n01_c1" fromLane="0" toLane="0" tl="n01" linkIndex="7" dir="s" state="M"/>
    <connection from=":n01_w2" to="n01ton11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10ton01" to=":n01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c0" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c1" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_c2" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w0" to=":n02_c2" fromLane="0" toLane="0" tl="n02" linkIndex="8" dir="s" state="M"/>
    <connection from=":n02_w0" to="n02ton01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03ton02" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w1" to=":n02_c0" fromLane="0" toLane="0" tl="n02" linkIndex="6" dir="s" state="M"/>
    <connection from=":n02_w1" to="n02ton03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton02" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w2" to=":n02_c1" fromLane="0" toLane="0" tl="n02" linkIndex="7" dir="s" state="M"/>
    <connection from=":n02_w2" to="n02ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01ton02" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_c0" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_c1" to=":n03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_c2" to=":n03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w0" to=":n03_c2" fromLane="0" toLane="0" tl="n03" linkIndex="8" dir="s" state="M"/>
    <connection from=":n03_w0" to="n03ton02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n04ton03" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w1" to=":n03_c0" fromLane="0" toLane="0" tl="n03" linkIndex="6" dir="s" state="M"/>
    <connection from=":n03_w1" to="n03ton04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton03" to=":n03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w2" to=":n03_c1" fromLane="0" toLane="0" tl="n03" linkIndex="7" dir="s" state="M"/>
    <connection from=":n03_w2" to="n03ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02ton03" to=":n03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_c0" to=":n04_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_c1" to=":n04_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_c2" to=":n04_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_w0" to=":n04_c2" fromLane="0" toLane="0" tl="n04" linkIndex="8" dir="s" state="M"/>
    <connection from=":n04_w0" to="n04ton03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n15ton04" to=":n04_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_w1" to=":n04_c0" fromLane="0" toLane="0" tl="n04" linkIndex="6" dir="s" state="M"/>
    <connection from=":n04_w1" to="n04ton15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n14ton04" to=":n04_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n04_w2" to=":n04_c1" fromLane="0" toLane="0" tl="n04" linkIndex="7" dir="s" state="M"/>
    <connection from=":n04_w2" to="n04ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03ton04" to=":n04_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c0" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c1" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_c2" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w0" to=":n10_c2" fromLane="0" toLane="0" tl="n10" linkIndex="8" dir="s" state="M"/>
    <connection from=":n10_w0" to="n10ton01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11ton10" to=":n10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w1" to=":n10_c0" fromLane="0" toLane="0" tl="n10" linkIndex="6" dir="s" state="M"/>
    <connection from=":n10_w1" to="n10ton11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20ton10" to=":n10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n10_w2" to=":n10_c1" fromLane="0" toLane="0" tl="n10" linkIndex="7" dir="s" state="M"/>
    <connection from=":n10_w2" to="n10ton20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01ton10" to=":n10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c0" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c1" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c2" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_c3" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w0" to=":n11_c3" fromLane="0" toLane="0" tl="n11" linkIndex="15" dir="s" state="M"/>
    <connection from=":n11_w0" to="n11ton01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton11" to=":n11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w1" to=":n11_c0" fromLane="0" toLane="0" tl="n11" linkIndex="12" dir="s" state="M"/>
    <connection from=":n11_w1" to="n11ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21ton11" to=":n11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w2" to=":n11_c1" fromLane="0" toLane="0" tl="n11" linkIndex="13" dir="s" state="M"/>
    <connection from=":n11_w2" to="n11ton21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10ton11" to=":n11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n11_w3" to=":n11_c2" fromLane="0" toLane="0" tl="n11" linkIndex="14" dir="s" state="M"/>
    <connection from=":n11_w3" to="n11ton10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01ton11" to=":n11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c0" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c1" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c2" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_c3" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w0" to=":n12_c3" fromLane="0" toLane="0" tl="n12" linkIndex="15" dir="s" state="M"/>
    <connection from=":n12_w0" to="n12ton02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton12" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w1" to=":n12_c0" fromLane="0" toLane="0" tl="n12" linkIndex="12" dir="s" state="M"/>
    <connection from=":n12_w1" to="n12ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22ton12" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w2" to=":n12_c1" fromLane="0" toLane="0" tl="n12" linkIndex="13" dir="s" state="M"/>
    <connection from=":n12_w2" to="n12ton22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11ton12" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w3" to=":n12_c2" fromLane="0" toLane="0" tl="n12" linkIndex="14" dir="s" state="M"/>
    <connection from=":n12_w3" to="n12ton11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02ton12" to=":n12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c0" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c1" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c2" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c3" to=":n13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w0" to=":n13_c3" fromLane="0" toLane="0" tl="n13" linkIndex="15" dir="s" state="M"/>
    <connection from=":n13_w0" to="n13ton03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n14ton13" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w1" to=":n13_c0" fromLane="0" toLane="0" tl="n13" linkIndex="12" dir="s" state="M"/>
    <connection from=":n13_w1" to="n13ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton13" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w2" to=":n13_c1" fromLane="0" toLane="0" tl="n13" linkIndex="13" dir="s" state="M"/>
    <connection from=":n13_w2" to="n13ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton13" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w3" to=":n13_c2" fromLane="0" toLane="0" tl="n13" linkIndex="14" dir="s" state="M"/>
    <connection from=":n13_w3" to="n13ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03ton13" to=":n13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c0" to=":n14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c1" to=":n14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c2" to=":n14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c3" to=":n14_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w0" to=":n14_c3" fromLane="0" toLane="0" tl="n14" linkIndex="15" dir="s" state="M"/>
    <connection from=":n14_w0" to="n14ton04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n15ton14" to=":n14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w1" to=":n14_c0" fromLane="0" toLane="0" tl="n14" linkIndex="12" dir="s" state="M"/>
    <connection from=":n14_w1" to="n14ton15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton14" to=":n14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w2" to=":n14_c1" fromLane="0" toLane="0" tl="n14" linkIndex="13" dir="s" state="M"/>
    <connection from=":n14_w2" to="n14ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton14" to=":n14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w3" to=":n14_c2" fromLane="0" toLane="0" tl="n14" linkIndex="14" dir="s" state="M"/>
    <connection from=":n14_w3" to="n14ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n04ton14" to=":n14_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_c0" to=":n15_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_c1" to=":n15_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_c2" to=":n15_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_w0" to=":n15_c2" fromLane="0" toLane="0" tl="n15" linkIndex="8" dir="s" state="M"/>
    <connection from=":n15_w0" to="n15ton04" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n25ton15" to=":n15_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_w1" to=":n15_c0" fromLane="0" toLane="0" tl="n15" linkIndex="6" dir="s" state="M"/>
    <connection from=":n15_w1" to="n15ton25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n14ton15" to=":n15_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n15_w2" to=":n15_c1" fromLane="0" toLane="0" tl="n15" linkIndex="7" dir="s" state="M"/>
    <connection from=":n15_w2" to="n15ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n04ton15" to=":n15_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c0" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c1" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_c2" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w0" to=":n20_c2" fromLane="0" toLane="0" tl="n20" linkIndex="8" dir="s" state="M"/>
    <connection from=":n20_w0" to="n20ton10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21ton20" to=":n20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w1" to=":n20_c0" fromLane="0" toLane="0" tl="n20" linkIndex="6" dir="s" state="M"/>
    <connection from=":n20_w1" to="n20ton21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30ton20" to=":n20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n20_w2" to=":n20_c1" fromLane="0" toLane="0" tl="n20" linkIndex="7" dir="s" state="M"/>
    <connection from=":n20_w2" to="n20ton30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n10ton20" to=":n20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c0" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c1" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c2" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_c3" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w0" to=":n21_c3" fromLane="0" toLane="0" tl="n21" linkIndex="15" dir="s" state="M"/>
    <connection from=":n21_w0" to="n21ton11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22ton21" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w1" to=":n21_c0" fromLane="0" toLane="0" tl="n21" linkIndex="12" dir="s" state="M"/>
    <connection from=":n21_w1" to="n21ton22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31ton21" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w2" to=":n21_c1" fromLane="0" toLane="0" tl="n21" linkIndex="13" dir="s" state="M"/>
    <connection from=":n21_w2" to="n21ton31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20ton21" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w3" to=":n21_c2" fromLane="0" toLane="0" tl="n21" linkIndex="14" dir="s" state="M"/>
    <connection from=":n21_w3" to="n21ton20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11ton21" to=":n21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c0" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c1" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c2" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c3" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w0" to=":n22_c3" fromLane="0" toLane="0" tl="n22" linkIndex="15" dir="s" state="M"/>
    <connection from=":n22_w0" to="n22ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton22" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w1" to=":n22_c0" fromLane="0" toLane="0" tl="n22" linkIndex="12" dir="s" state="M"/>
    <connection from=":n22_w1" to="n22ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton22" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w2" to=":n22_c1" fromLane="0" toLane="0" tl="n22" linkIndex="13" dir="s" state="M"/>
    <connection from=":n22_w2" to="n22ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21ton22" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w3" to=":n22_c2" fromLane="0" toLane="0" tl="n22" linkIndex="14" dir="s" state="M"/>
    <connection from=":n22_w3" to="n22ton21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton22" to=":n22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c0" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c1" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c2" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c3" to=":n23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w0" to=":n23_c3" fromLane="0" toLane="0" tl="n23" linkIndex="15" dir="s" state="M"/>
    <connection from=":n23_w0" to="n23ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton23" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w1" to=":n23_c0" fromLane="0" toLane="0" tl="n23" linkIndex="12" dir="s" state="M"/>
    <connection from=":n23_w1" to="n23ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton23" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w2" to=":n23_c1" fromLane="0" toLane="0" tl="n23" linkIndex="13" dir="s" state="M"/>
    <connection from=":n23_w2" to="n23ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22ton23" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w3" to=":n23_c2" fromLane="0" toLane="0" tl="n23" linkIndex="14" dir="s" state="M"/>
    <connection from=":n23_w3" to="n23ton22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton23" to=":n23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c0" to=":n24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c1" to=":n24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c2" to=":n24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c3" to=":n24_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w0" to=":n24_c3" fromLane="0" toLane="0" tl="n24" linkIndex="15" dir="s" state="M"/>
    <connection from=":n24_w0" to="n24ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n25ton24" to=":n24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w1" to=":n24_c0" fromLane="0" toLane="0" tl="n24" linkIndex="12" dir="s" state="M"/>
    <connection from=":n24_w1" to="n24ton25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n34ton24" to=":n24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w2" to=":n24_c1" fromLane="0" toLane="0" tl="n24" linkIndex="13" dir="s" state="M"/>
    <connection from=":n24_w2" to="n24ton34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton24" to=":n24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w3" to=":n24_c2" fromLane="0" toLane="0" tl="n24" linkIndex="14" dir="s" state="M"/>
    <connection from=":n24_w3" to="n24ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n14ton24" to=":n24_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_c0" to=":n25_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_c1" to=":n25_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_c2" to=":n25_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_w0" to=":n25_c2" fromLane="0" toLane="0" tl="n25" linkIndex="8" dir="s" state="M"/>
    <connection from=":n25_w0" to="n25ton15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n35ton25" to=":n25_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_w1" to=":n25_c0" fromLane="0" toLane="0" tl="n25" linkIndex="6" dir="s" state="M"/>
    <connection from=":n25_w1" to="n25ton35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton25" to=":n25_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n25_w2" to=":n25_c1" fromLane="0" toLane="0" tl="n25" linkIndex="7" dir="s" state="M"/>
    <connection from=":n25_w2" to="n25ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n15ton25" to=":n25_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_c0" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_c1" to=":n30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_c2" to=":n30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w0" to=":n30_c2" fromLane="0" toLane="0" tl="n30" linkIndex="8" dir="s" state="M"/>
    <connection from=":n30_w0" to="n30ton20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31ton30" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w1" to=":n30_c0" fromLane="0" toLane="0" tl="n30" linkIndex="6" dir="s" state="M"/>
    <connection from=":n30_w1" to="n30ton31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n40ton30" to=":n30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w2" to=":n30_c1" fromLane="0" toLane="0" tl="n30" linkIndex="7" dir="s" state="M"/>
    <connection from=":n30_w2" to="n30ton40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20ton30" to=":n30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c0" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c1" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c2" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c3" to=":n31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w0" to=":n31_c3" fromLane="0" toLane="0" tl="n31" linkIndex="15" dir="s" state="M"/>
    <connection from=":n31_w0" to="n31ton21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton31" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w1" to=":n31_c0" fromLane="0" toLane="0" tl="n31" linkIndex="12" dir="s" state="M"/>
    <connection from=":n31_w1" to="n31ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton31" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w2" to=":n31_c1" fromLane="0" toLane="0" tl="n31" linkIndex="13" dir="s" state="M"/>
    <connection from=":n31_w2" to="n31ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30ton31" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w3" to=":n31_c2" fromLane="0" toLane="0" tl="n31" linkIndex="14" dir="s" state="M"/>
    <connection from=":n31_w3" to="n31ton30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21ton31" to=":n31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c0" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c1" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c2" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_c3" to=":n32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w0" to=":n32_c3" fromLane="0" toLane="0" tl="n32" linkIndex="15" dir="s" state="M"/>
    <connection from=":n32_w0" to="n32ton22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton32" to=":n32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w1" to=":n32_c0" fromLane="0" toLane="0" tl="n32" linkIndex="12" dir="s" state="M"/>
    <connection from=":n32_w1" to="n32ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n42ton32" to=":n32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w2" to=":n32_c1" fromLane="0" toLane="0" tl="n32" linkIndex="13" dir="s" state="M"/>
    <connection from=":n32_w2" to="n32ton42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31ton32" to=":n32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n32_w3" to=":n32_c2" fromLane="0" toLane="0" tl="n32" linkIndex="14" dir="s" state="M"/>
    <connection from=":n32_w3" to="n32ton31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22ton32" to=":n32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_c0" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_c1" to=":n33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_c2" to=":n33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_c3" to=":n33_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w0" to=":n33_c3" fromLane="0" toLane="0" tl="n33" linkIndex="15" dir="s" state="M"/>
    <connection from=":n33_w0" to="n33ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n34ton33" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w1" to=":n33_c0" fromLane="0" toLane="0" tl="n33" linkIndex="12" dir="s" state="M"/>
    <connection from=":n33_w1" to="n33ton34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n43ton33" to=":n33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w2" to=":n33_c1" fromLane="0" toLane="0" tl="n33" linkIndex="13" dir="s" state="M"/>
    <connection from=":n33_w2" to="n33ton43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton33" to=":n33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w3" to=":n33_c2" fromLane="0" toLane="0" tl="n33" linkIndex="14" dir="s" state="M"/>
    <connection from=":n33_w3" to="n33ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton33" to=":n33_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_c0" to=":n34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_c1" to=":n34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_c2" to=":n34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_c3" to=":n34_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_w0" to=":n34_c3" fromLane="0" toLane="0" tl="n34" linkIndex="15" dir="s" state="M"/>
    <connection from=":n34_w0" to="n34ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n35ton34" to=":n34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_w1" to=":n34_c0" fromLane="0" toLane="0" tl="n34" linkIndex="12" dir="s" state="M"/>
    <connection from=":n34_w1" to="n34ton35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n44ton34" to=":n34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_w2" to=":n34_c1" fromLane="0" toLane="0" tl="n34" linkIndex="13" dir="s" state="M"/>
    <connection from=":n34_w2" to="n34ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton34" to=":n34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_w3" to=":n34_c2" fromLane="0" toLane="0" tl="n34" linkIndex="14" dir="s" state="M"/>
    <connection from=":n34_w3" to="n34ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton34" to=":n34_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_c0" to=":n35_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_c1" to=":n35_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_c2" to=":n35_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_w0" to=":n35_c2" fromLane="0" toLane="0" tl="n35" linkIndex="8" dir="s" state="M"/>
    <connection from=":n35_w0" to="n35ton25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n45ton35" to=":n35_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_w1" to=":n35_c0" fromLane="0" toLane="0" tl="n35" linkIndex="6" dir="s" state="M"/>
    <connection from=":n35_w1" to="n35ton45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n34ton35" to=":n35_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n35_w2" to=":n35_c1" fromLane="0" toLane="0" tl="n35" linkIndex="7" dir="s" state="M"/>
    <connection from=":n35_w2" to="n35ton34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n25ton35" to=":n35_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n40_c0" to=":n40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n40_c1" to=":n40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n40_c2" to=":n40_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n40_w0" to=":n40_c2" fromLane="0" toLane="0" tl="n40" linkIndex="8" dir="s" state="M"/>
    <connection from=":n40_w0" to="n40ton30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton40" to=":n40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n40_w1" to=":n40_c0" fromLane="0" toLane="0" tl="n40" linkIndex="6" dir="s" state="M"/>
    <connection from=":n40_w1" to="n40ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n51ton40" to=":n40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n40_w2" to=":n40_c1" fromLane="0" toLane="0" tl="n40" linkIndex="7" dir="s" state="M"/>
    <connection from=":n40_w2" to="n40ton51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30ton40" to=":n40_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c0" to=":n41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c1" to=":n41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c2" to=":n41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c3" to=":n41_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w0" to=":n41_c3" fromLane="0" toLane="0" tl="n41" linkIndex="15" dir="s" state="M"/>
    <connection from=":n41_w0" to="n41ton31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n42ton41" to=":n41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w1" to=":n41_c0" fromLane="0" toLane="0" tl="n41" linkIndex="12" dir="s" state="M"/>
    <connection from=":n41_w1" to="n41ton42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n51ton41" to=":n41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w2" to=":n41_c1" fromLane="0" toLane="0" tl="n41" linkIndex="13" dir="s" state="M"/>
    <connection from=":n41_w2" to="n41ton51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n40ton41" to=":n41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w3" to=":n41_c2" fromLane="0" toLane="0" tl="n41" linkIndex="14" dir="s" state="M"/>
    <connection from=":n41_w3" to="n41ton40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31ton41" to=":n41_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c0" to=":n42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c1" to=":n42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c2" to=":n42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c3" to=":n42_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w0" to=":n42_c3" fromLane="0" toLane="0" tl="n42" linkIndex="15" dir="s" state="M"/>
    <connection from=":n42_w0" to="n42ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n43ton42" to=":n42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w1" to=":n42_c0" fromLane="0" toLane="0" tl="n42" linkIndex="12" dir="s" state="M"/>
    <connection from=":n42_w1" to="n42ton43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n52ton42" to=":n42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w2" to=":n42_c1" fromLane="0" toLane="0" tl="n42" linkIndex="13" dir="s" state="M"/>
    <connection from=":n42_w2" to="n42ton52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton42" to=":n42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w3" to=":n42_c2" fromLane="0" toLane="0" tl="n42" linkIndex="14" dir="s" state="M"/>
    <connection from=":n42_w3" to="n42ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton42" to=":n42_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c0" to=":n43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c1" to=":n43_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c2" to=":n43_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c3" to=":n43_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w0" to=":n43_c3" fromLane="0" toLane="0" tl="n43" linkIndex="15" dir="s" state="M"/>
    <connection from=":n43_w0" to="n43ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n44ton43" to=":n43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w1" to=":n43_c0" fromLane="0" toLane="0" tl="n43" linkIndex="12" dir="s" state="M"/>
    <connection from=":n43_w1" to="n43ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n53ton43" to=":n43_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w2" to=":n43_c1" fromLane="0" toLane="0" tl="n43" linkIndex="13" dir="s" state="M"/>
    <connection from=":n43_w2" to="n43ton53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n42ton43" to=":n43_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w3" to=":n43_c2" fromLane="0" toLane="0" tl="n43" linkIndex="14" dir="s" state="M"/>
    <connection from=":n43_w3" to="n43ton42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton43" to=":n43_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c0" to=":n44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c1" to=":n44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c2" to=":n44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c3" to=":n44_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w0" to=":n44_c3" fromLane="0" toLane="0" tl="n44" linkIndex="15" dir="s" state="M"/>
    <connection from=":n44_w0" to="n44ton34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n45ton44" to=":n44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w1" to=":n44_c0" fromLane="0" toLane="0" tl="n44" linkIndex="12" dir="s" state="M"/>
    <connection from=":n44_w1" to="n44ton45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n54ton44" to=":n44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w2" to=":n44_c1" fromLane="0" toLane="0" tl="n44" linkIndex="13" dir="s" state="M"/>
    <connection from=":n44_w2" to="n44ton54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n43ton44" to=":n44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w3" to=":n44_c2" fromLane="0" toLane="0" tl="n44" linkIndex="14" dir="s" state="M"/>
    <connection from=":n44_w3" to="n44ton43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n34ton44" to=":n44_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n45_c0" to=":n45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n45_c1" to=":n45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n45_c2" to=":n45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n45_w0" to=":n45_c2" fromLane="0" toLane="0" tl="n45" linkIndex="8" dir="s" state="M"/>
    <connection from=":n45_w0" to="n45ton35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n54ton45" to=":n45_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n45_w1" to=":n45_c0" fromLane="0" toLane="0" tl="n45" linkIndex="6" dir="s" state="M"/>
    <connection from=":n45_w1" to="n45ton54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n44ton45" to=":n45_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n45_w2" to=":n45_c1" fromLane="0" toLane="0" tl="n45" linkIndex="7" dir="s" state="M"/>
    <connection from=":n45_w2" to="n45ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n35ton45" to=":n45_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n51_c0" to=":n51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n51_c1" to=":n51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n51_c2" to=":n51_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n51_w0" to=":n51_c2" fromLane="0" toLane="0" tl="n51" linkIndex="8" dir="s" state="M"/>
    <connection from=":n51_w0" to="n51ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n52ton51" to=":n51_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n51_w1" to=":n51_c0" fromLane="0" toLane="0" tl="n51" linkIndex="6" dir="s" state="M"/>
    <connection from=":n51_w1" to="n51ton52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n40ton51" to=":n51_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n51_w2" to=":n51_c1" fromLane="0" toLane="0" tl="n51" linkIndex="7" dir="s" state="M"/>
    <connection from=":n51_w2" to="n51ton40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton51" to=":n51_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_c0" to=":n52_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_c1" to=":n52_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_c2" to=":n52_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_w0" to=":n52_c2" fromLane="0" toLane="0" tl="n52" linkIndex="8" dir="s" state="M"/>
    <connection from=":n52_w0" to="n52ton42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n53ton52" to=":n52_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_w1" to=":n52_c0" fromLane="0" toLane="0" tl="n52" linkIndex="6" dir="s" state="M"/>
    <connection from=":n52_w1" to="n52ton53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n51ton52" to=":n52_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n52_w2" to=":n52_c1" fromLane="0" toLane="0" tl="n52" linkIndex="7" dir="s" state="M"/>
    <connection from=":n52_w2" to="n52ton51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n42ton52" to=":n52_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_c0" to=":n53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_c1" to=":n53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_c2" to=":n53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_w0" to=":n53_c2" fromLane="0" toLane="0" tl="n53" linkIndex="8" dir="s" state="M"/>
    <connection from=":n53_w0" to="n53ton43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n54ton53" to=":n53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_w1" to=":n53_c0" fromLane="0" toLane="0" tl="n53" linkIndex="6" dir="s" state="M"/>
    <connection from=":n53_w1" to="n53ton54" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n52ton53" to=":n53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_w2" to=":n53_c1" fromLane="0" toLane="0" tl="n53" linkIndex="7" dir="s" state="M"/>
    <connection from=":n53_w2" to="n53ton52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n43ton53" to=":n53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_c0" to=":n54_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_c1" to=":n54_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_c2" to=":n54_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_w0" to=":n54_c2" fromLane="0" toLane="0" tl="n54" linkIndex="8" dir="s" state="M"/>
    <connection from=":n54_w0" to="n54ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n45ton54" to=":n54_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_w1" to=":n54_c0" fromLane="0" toLane="0" tl="n54" linkIndex="6" dir="s" state="M"/>
    <connection from=":n54_w1" to="n54ton45" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n53ton54" to=":n54_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n54_w2" to=":n54_c1" fromLane="0" toLane="0" tl="n54" linkIndex="7" dir="s" state="M"/>
    <connection from=":n54_w2" to="n54ton53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n44ton54" to=":n54_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
