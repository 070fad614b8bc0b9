<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T10:08:49.285425+00:00 by Eclipse SUMO netgenerate 1.28.0
<netgenerateConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="5"/>
        <grid.length value="100"/>
    </grid_network>

    <output>
        <output-file value="town01.net.xml.tmp.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="1"/>
        <default.speed value="11.11"/>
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

</netgenerateConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="0.00,0.00,400.00,400.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="-1.60,5.20 -1.18,2.22 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.83,3.62 1.60,5.20"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0A1 A1A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.20,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,111.20 -1.60,88.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,111.20 -0.89,106.24"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,106.24 -0.80,105.60 1.60,101.60 5.60,99.20 11.20,98.40"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,101.60 7.00,102.20 4.00,104.00 2.20,107.00 2.17,107.20"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,101.60 5.60,100.80 1.60,98.40 -0.80,94.40 -1.03,92.80"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,107.20 1.60,111.20"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,92.80 -1.60,88.80"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,88.80 2.20,93.00 4.00,96.00 7.00,97.80 7.20,97.83"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,88.80 1.60,111.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,97.83 11.20,98.40"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,109.20 -3.20,109.20" outlineShape="3.20,111.20 -3.20,111.20 -3.20,107.20 3.94,107.20 3.42,108.76"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,96.80 9.20,103.20" outlineShape="11.20,96.70 11.20,103.30 8.76,103.42 7.20,103.94 7.20,96.06 8.76,96.58"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,90.80 3.20,90.80" outlineShape="-3.20,88.80 3.20,88.80 3.42,91.24 3.94,92.80 -3.20,92.80"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,92.80 -3.20,88.80 -5.20,88.80 -5.20,111.20 -3.20,111.20 -3.20,107.20"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,111.20 5.20,111.20 11.20,105.20 11.20,103.20 8.76,103.42 6.76,104.09 5.20,105.20 4.09,106.76 3.42,108.76"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,96.80 11.20,94.80 5.20,88.80 3.20,88.80 3.42,91.24 4.09,93.24 5.20,94.80 6.76,95.91 8.76,96.58"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,211.20 -1.60,188.80"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,211.20 -0.89,206.24"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,206.24 -0.80,205.60 1.60,201.60 5.60,199.20 11.20,198.40"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,201.60 7.00,202.20 4.00,204.00 2.20,207.00 2.17,207.20"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,201.60 5.60,200.80 1.60,198.40 -0.80,194.40 -1.03,192.80"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,207.20 1.60,211.20"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,192.80 -1.60,188.80"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,188.80 2.20,193.00 4.00,196.00 7.00,197.80 7.20,197.83"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,188.80 1.60,211.20"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,197.83 11.20,198.40"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A3 A3A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,209.20 -3.20,209.20" outlineShape="3.20,211.20 -3.20,211.20 -3.20,207.20 3.94,207.20 3.42,208.76"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2B2 B2A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,196.80 9.20,203.20" outlineShape="11.20,196.70 11.20,203.30 8.76,203.42 7.20,203.94 7.20,196.06 8.76,196.58"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,190.80 3.20,190.80" outlineShape="-3.20,188.80 3.20,188.80 3.42,191.24 3.94,192.80 -3.20,192.80"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,192.80 -3.20,188.80 -5.20,188.80 -5.20,211.20 -3.20,211.20 -3.20,207.20"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,211.20 5.20,211.20 11.20,205.20 11.20,203.20 8.76,203.42 6.76,204.09 5.20,205.20 4.09,206.76 3.42,208.76"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,196.80 11.20,194.80 5.20,188.80 3.20,188.80 3.42,191.24 4.09,193.24 5.20,194.80 6.76,195.91 8.76,196.58"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,311.20 -1.60,288.80"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,311.20 -0.89,306.24"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,306.24 -0.80,305.60 1.60,301.60 5.60,299.20 11.20,298.40"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,301.60 7.00,302.20 4.00,304.00 2.20,307.00 2.17,307.20"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,301.60 5.60,300.80 1.60,298.40 -0.80,294.40 -1.03,292.80"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,307.20 1.60,311.20"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,292.80 -1.60,288.80"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,288.80 2.20,293.00 4.00,296.00 7.00,297.80 7.20,297.83"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,288.80 1.60,311.20"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,297.83 11.20,298.40"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3A4 A4A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,309.20 -3.20,309.20" outlineShape="3.20,311.20 -3.20,311.20 -3.20,307.20 3.94,307.20 3.42,308.76"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3B3 B3A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,296.80 9.20,303.20" outlineShape="11.20,296.80 11.20,303.20 8.76,303.42 7.20,303.94 7.20,296.06 8.76,296.58"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3A2 A2A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,290.80 3.20,290.80" outlineShape="-3.20,288.80 3.20,288.80 3.42,291.24 3.94,292.80 -3.20,292.80"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,292.80 -3.20,288.80 -5.20,288.80 -5.20,311.20 -3.20,311.20 -3.20,307.20"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,311.20 5.20,311.20 11.20,305.20 11.20,303.20 8.76,303.42 6.76,304.09 5.20,305.20 4.09,306.76 3.42,308.76"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,296.80 11.20,294.80 5.20,288.80 3.20,288.80 3.42,291.24 4.09,293.24 5.20,294.80 6.76,295.91 8.76,296.58"/>
    </edge>
    <edge id=":A4_0" function="internal">
        <lane id=":A4_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="5.20,401.60 2.22,401.18 0.10,399.90 -1.17,397.78 -1.60,394.80"/>
    </edge>
    <edge id=":A4_1" function="internal">
        <lane id=":A4_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="1.60,394.80 1.82,396.38 2.50,397.50 3.62,398.17 5.20,398.40"/>
    </edge>
    <edge id=":A4_c0" function="crossing" crossingEdges="A4B4 B4A4">
        <lane id=":A4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,396.80 3.20,403.20" outlineShape="5.20,396.80 5.20,403.20 1.20,404.64 2.02,404.91 5.20,405.20 5.20,403.20 1.20,403.20 1.20,396.80 3.20,394.80 3.26,395.41 3.42,395.91 3.70,396.30 4.09,396.58 4.59,396.74"/>
    </edge>
    <edge id=":A4_w0" function="walkingarea">
        <lane id=":A4_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,394.80 -5.20,394.80 -4.91,397.98 -4.04,400.58 -2.60,402.60 -0.58,404.04 2.02,404.91 5.20,405.20 5.20,403.20 2.63,402.97 0.53,402.27 -1.10,401.10 -2.27,399.47 -2.97,397.37"/>
    </edge>
    <edge id=":A4_w1" function="walkingarea">
        <lane id=":A4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,396.80 5.20,394.80 3.20,394.80 3.26,395.41 3.42,395.91 3.70,396.30 4.09,396.58 4.59,396.74"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,11.20 97.80,7.00 96.00,4.00 93.00,2.20 92.80,2.17"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="98.40,11.20 99.20,5.60 101.60,1.60 105.60,-0.80 107.20,-1.03"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,2.17 88.80,1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="107.20,-1.03 111.20,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,1.60 107.00,2.20 104.00,4.00 102.20,7.00 102.17,7.20"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,1.60 88.80,1.60"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,7.20 101.60,11.20"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,-1.60 111.20,-1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,-1.60 93.76,-0.89"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,-0.89 94.40,-0.80 98.40,1.60 100.80,5.60 101.60,11.20"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,9.20 96.80,9.20" outlineShape="103.30,11.20 96.70,11.20 96.58,8.76 96.06,7.20 103.94,7.20 103.42,8.76"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,-3.20 109.20,3.20" outlineShape="111.20,-3.20 111.20,3.20 108.76,3.42 107.20,3.94 107.20,-3.20"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,3.20 90.80,-3.20" outlineShape="88.80,3.20 88.80,-3.20 92.80,-3.20 92.80,3.94 91.24,3.42"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,3.20 88.80,5.20 94.80,11.20 96.80,11.20 96.58,8.76 95.91,6.76 94.80,5.20 93.24,4.09 91.24,3.42"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,11.20 105.20,11.20 111.20,5.20 111.20,3.20 108.76,3.42 106.76,4.09 105.20,5.20 104.09,6.76 103.42,8.76"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="107.20,-3.20 111.20,-3.20 111.20,-5.20 88.80,-5.20 88.80,-3.20 92.80,-3.20"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,111.20 97.80,107.00 96.00,104.00 93.00,102.20 92.80,102.17"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,111.20 98.40,88.80"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,111.20 99.11,106.24"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,102.17 88.80,101.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,106.24 99.20,105.60 101.60,101.60 105.60,99.20 111.20,98.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,101.60 107.00,102.20 104.00,104.00 102.20,107.00 102.17,107.20"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,101.60 88.80,101.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,101.60 106.24,100.89"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,107.20 101.60,111.20"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,100.89 105.60,100.80 101.60,98.40 99.20,94.40 98.40,88.80"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,88.80 102.20,93.00 104.00,96.00 107.00,97.80 107.20,97.83"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,88.80 101.60,111.20"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,88.80 100.89,93.76"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,97.83 111.20,98.40"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,93.76 100.80,94.40 98.40,98.40 94.40,100.80 88.80,101.60"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,98.40 93.00,97.80 96.00,96.00 97.80,93.00 97.83,92.80"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,98.40 111.20,98.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,98.40 93.76,99.11"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,92.80 98.40,88.80"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,99.11 94.40,99.20 98.40,101.60 100.80,105.60 101.60,111.20"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,109.20 96.80,109.20" outlineShape="103.30,111.20 96.70,111.20 96.58,108.76 96.06,107.20 103.94,107.20 103.42,108.76"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,96.80 109.20,103.20" outlineShape="111.20,96.70 111.20,103.30 108.76,103.42 107.20,103.94 107.20,96.06 108.76,96.58"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,90.80 103.20,90.80" outlineShape="96.70,88.80 103.30,88.80 103.42,91.24 103.94,92.80 96.06,92.80 96.58,91.24"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,103.20 90.80,96.80" outlineShape="88.80,103.30 88.80,96.70 91.24,96.58 92.80,96.06 92.80,103.94 91.24,103.42"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,103.20 88.80,105.20 94.80,111.20 96.80,111.20 96.58,108.76 95.91,106.76 94.80,105.20 93.24,104.09 91.24,103.42"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,111.20 105.20,111.20 111.20,105.20 111.20,103.20 108.76,103.42 106.76,104.09 105.20,105.20 104.09,106.76 103.42,108.76"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,96.80 111.20,94.80 105.20,88.80 103.20,88.80 103.42,91.24 104.09,93.24 105.20,94.80 106.76,95.91 108.76,96.58"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,88.80 94.80,88.80 88.80,94.80 88.80,96.80 91.24,96.58 93.24,95.91 94.80,94.80 95.91,93.24 96.58,91.24"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,211.20 97.80,207.00 96.00,204.00 93.00,202.20 92.80,202.17"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,211.20 98.40,188.80"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,211.20 99.11,206.24"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,202.17 88.80,201.60"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,206.24 99.20,205.60 101.60,201.60 105.60,199.20 111.20,198.40"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,201.60 107.00,202.20 104.00,204.00 102.20,207.00 102.17,207.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,201.60 88.80,201.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,201.60 106.24,200.89"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,207.20 101.60,211.20"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,200.89 105.60,200.80 101.60,198.40 99.20,194.40 98.40,188.80"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,188.80 102.20,193.00 104.00,196.00 107.00,197.80 107.20,197.83"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,188.80 101.60,211.20"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,188.80 100.89,193.76"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,197.83 111.20,198.40"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,193.76 100.80,194.40 98.40,198.40 94.40,200.80 88.80,201.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,198.40 93.00,197.80 96.00,196.00 97.80,193.00 97.83,192.80"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,198.40 111.20,198.40"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,198.40 93.76,199.11"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,192.80 98.40,188.80"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,199.11 94.40,199.20 98.40,201.60 100.80,205.60 101.60,211.20"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B3 B3B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,209.20 96.80,209.20" outlineShape="103.30,211.20 96.70,211.20 96.58,208.76 96.06,207.20 103.94,207.20 103.42,208.76"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,196.80 109.20,203.20" outlineShape="111.20,196.70 111.20,203.30 108.76,203.42 107.20,203.94 107.20,196.06 108.76,196.58"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,190.80 103.20,190.80" outlineShape="96.70,188.80 103.30,188.80 103.42,191.24 103.94,192.80 96.06,192.80 96.58,191.24"/>
    </edge>
    <edge id=":B2_c3" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,203.20 90.80,196.80" outlineShape="88.80,203.30 88.80,196.70 91.24,196.58 92.80,196.06 92.80,203.94 91.24,203.42"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,203.20 88.80,205.20 94.80,211.20 96.80,211.20 96.58,208.76 95.91,206.76 94.80,205.20 93.24,204.09 91.24,203.42"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,211.20 105.20,211.20 111.20,205.20 111.20,203.20 108.76,203.42 106.76,204.09 105.20,205.20 104.09,206.76 103.42,208.76"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,196.80 111.20,194.80 105.20,188.80 103.20,188.80 103.42,191.24 104.09,193.24 105.20,194.80 106.76,195.91 108.76,196.58"/>
    </edge>
    <edge id=":B2_w3" function="walkingarea">
        <lane id=":B2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,188.80 94.80,188.80 88.80,194.80 88.80,196.80 91.24,196.58 93.24,195.91 94.80,194.80 95.91,193.24 96.58,191.24"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="98.40,311.20 97.80,307.00 96.00,304.00 93.00,302.20 92.80,302.17"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="98.40,311.20 98.40,288.80"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="98.40,311.20 99.11,306.24"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.80,302.17 88.80,301.60"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="99.11,306.24 99.20,305.60 101.60,301.60 105.60,299.20 111.20,298.40"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="111.20,301.60 107.00,302.20 104.00,304.00 102.20,307.00 102.17,307.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,301.60 88.80,301.60"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,301.60 106.24,300.89"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="102.17,307.20 101.60,311.20"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,300.89 105.60,300.80 101.60,298.40 99.20,294.40 98.40,288.80"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,288.80 102.20,293.00 104.00,296.00 107.00,297.80 107.20,297.83"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.60,288.80 101.60,311.20"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.60,288.80 100.89,293.76"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,297.83 111.20,298.40"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="100.89,293.76 100.80,294.40 98.40,298.40 94.40,300.80 88.80,301.60"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,298.40 93.00,297.80 96.00,296.00 97.80,293.00 97.83,292.80"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,298.40 111.20,298.40"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.80,298.40 93.76,299.11"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,292.80 98.40,288.80"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="93.76,299.11 94.40,299.20 98.40,301.60 100.80,305.60 101.60,311.20"/>
    </edge>
    <edge id=":B3_c0" function="crossing" crossingEdges="B3B4 B4B3">
        <lane id=":B3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="103.20,309.20 96.80,309.20" outlineShape="103.30,311.20 96.70,311.20 96.58,308.76 96.06,307.20 103.94,307.20 103.42,308.76"/>
    </edge>
    <edge id=":B3_c1" function="crossing" crossingEdges="B3C3 C3B3">
        <lane id=":B3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,296.80 109.20,303.20" outlineShape="111.20,296.80 111.20,303.20 108.76,303.42 107.20,303.94 107.20,296.06 108.76,296.58"/>
    </edge>
    <edge id=":B3_c2" function="crossing" crossingEdges="B3B2 B2B3">
        <lane id=":B3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,290.80 103.20,290.80" outlineShape="96.70,288.80 103.30,288.80 103.42,291.24 103.94,292.80 96.06,292.80 96.58,291.24"/>
    </edge>
    <edge id=":B3_c3" function="crossing" crossingEdges="B3A3 A3B3">
        <lane id=":B3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,303.20 90.80,296.80" outlineShape="88.80,303.20 88.80,296.80 91.24,296.58 92.80,296.06 92.80,303.94 91.24,303.42"/>
    </edge>
    <edge id=":B3_w0" function="walkingarea">
        <lane id=":B3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="88.80,303.20 88.80,305.20 94.80,311.20 96.80,311.20 96.58,308.76 95.91,306.76 94.80,305.20 93.24,304.09 91.24,303.42"/>
    </edge>
    <edge id=":B3_w1" function="walkingarea">
        <lane id=":B3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="103.20,311.20 105.20,311.20 111.20,305.20 111.20,303.20 108.76,303.42 106.76,304.09 105.20,305.20 104.09,306.76 103.42,308.76"/>
    </edge>
    <edge id=":B3_w2" function="walkingarea">
        <lane id=":B3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,296.80 111.20,294.80 105.20,288.80 103.20,288.80 103.42,291.24 104.09,293.24 105.20,294.80 106.76,295.91 108.76,296.58"/>
    </edge>
    <edge id=":B3_w3" function="walkingarea">
        <lane id=":B3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,288.80 94.80,288.80 88.80,294.80 88.80,296.80 91.24,296.58 93.24,295.91 94.80,294.80 95.91,293.24 96.58,291.24"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="111.20,401.60 88.80,401.60"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="111.20,401.60 106.24,400.89"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="106.24,400.89 105.60,400.80 101.60,398.40 99.20,394.40 98.40,388.80"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.60,388.80 102.20,393.00 104.00,396.00 107.00,397.80 107.20,397.83"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="101.60,388.80 100.80,394.40 98.40,398.40 94.40,400.80 92.80,401.03"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="107.20,397.83 111.20,398.40"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="92.80,401.03 88.80,401.60"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.80,398.40 93.00,397.80 96.00,396.00 97.80,393.00 97.83,392.80"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.80,398.40 111.20,398.40"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.83,392.80 98.40,388.80"/>
    </edge>
    <edge id=":B4_c0" function="crossing" crossingEdges="B4C4 C4B4">
        <lane id=":B4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="109.20,396.80 109.20,403.20" outlineShape="111.20,396.80 111.20,403.20 107.20,403.20 107.20,396.06 108.76,396.58"/>
    </edge>
    <edge id=":B4_c1" function="crossing" crossingEdges="B4B3 B3B4">
        <lane id=":B4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="96.80,390.80 103.20,390.80" outlineShape="96.70,388.80 103.30,388.80 103.42,391.24 103.94,392.80 96.06,392.80 96.58,391.24"/>
    </edge>
    <edge id=":B4_c2" function="crossing" crossingEdges="B4A4 A4B4">
        <lane id=":B4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="90.80,403.20 90.80,396.80" outlineShape="88.80,403.20 88.80,396.80 91.24,396.58 92.80,396.06 92.80,403.20"/>
    </edge>
    <edge id=":B4_w0" function="walkingarea">
        <lane id=":B4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="92.80,403.20 88.80,403.20 88.80,405.20 111.20,405.20 111.20,403.20 107.20,403.20"/>
    </edge>
    <edge id=":B4_w1" function="walkingarea">
        <lane id=":B4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="111.20,396.80 111.20,394.80 105.20,388.80 103.20,388.80 103.42,391.24 104.09,393.24 105.20,394.80 106.76,395.91 108.76,396.58"/>
    </edge>
    <edge id=":B4_w2" function="walkingarea">
        <lane id=":B4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="96.80,388.80 94.80,388.80 88.80,394.80 88.80,396.80 91.24,396.58 93.24,395.91 94.80,394.80 95.91,393.24 96.58,391.24"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,11.20 197.80,7.00 196.00,4.00 193.00,2.20 192.80,2.17"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="198.40,11.20 199.20,5.60 201.60,1.60 205.60,-0.80 207.20,-1.03"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,2.17 188.80,1.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="207.20,-1.03 211.20,-1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,1.60 207.00,2.20 204.00,4.00 202.20,7.00 202.17,7.20"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,1.60 188.80,1.60"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,7.20 201.60,11.20"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,-1.60 211.20,-1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,-1.60 193.76,-0.89"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,-0.89 194.40,-0.80 198.40,1.60 200.80,5.60 201.60,11.20"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,9.20 196.80,9.20" outlineShape="203.30,11.20 196.70,11.20 196.58,8.76 196.06,7.20 203.94,7.20 203.42,8.76"/>
    </edge>
    <edge id=":C0_c1" function="crossing" crossingEdges="C0D0 D0C0">
        <lane id=":C0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,-3.20 209.20,3.20" outlineShape="211.20,-3.20 211.20,3.30 211.20,3.20 208.76,3.42 207.20,3.94 207.20,-3.20"/>
    </edge>
    <edge id=":C0_c2" function="crossing" crossingEdges="C0B0 B0C0">
        <lane id=":C0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,3.20 190.80,-3.20" outlineShape="188.80,3.20 188.80,-3.20 192.80,-3.20 192.80,3.94 191.24,3.42"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,3.20 188.80,5.20 194.80,11.20 196.80,11.20 196.58,8.76 195.91,6.76 194.80,5.20 193.24,4.09 191.24,3.42"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,11.20 205.20,11.20 211.20,5.20 211.20,3.20 208.76,3.42 206.76,4.09 205.20,5.20 204.09,6.76 203.42,8.76"/>
    </edge>
    <edge id=":C0_w2" function="walkingarea">
        <lane id=":C0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="207.20,-3.20 211.20,-3.20 211.20,-5.20 188.80,-5.20 188.80,-3.20 192.80,-3.20"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,111.20 197.80,107.00 196.00,104.00 193.00,102.20 192.80,102.17"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,111.20 198.40,88.80"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,111.20 199.11,106.24"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,102.17 188.80,101.60"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,106.24 199.20,105.60 201.60,101.60 205.60,99.20 211.20,98.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,101.60 207.00,102.20 204.00,104.00 202.20,107.00 202.17,107.20"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,101.60 188.80,101.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,101.60 206.24,100.89"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,107.20 201.60,111.20"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,100.89 205.60,100.80 201.60,98.40 199.20,94.40 198.40,88.80"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,88.80 202.20,93.00 204.00,96.00 207.00,97.80 207.20,97.83"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,88.80 201.60,111.20"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,88.80 200.89,93.76"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,97.83 211.20,98.40"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,93.76 200.80,94.40 198.40,98.40 194.40,100.80 188.80,101.60"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,98.40 193.00,97.80 196.00,96.00 197.80,93.00 197.83,92.80"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,98.40 211.20,98.40"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,98.40 193.76,99.11"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,92.80 198.40,88.80"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,99.11 194.40,99.20 198.40,101.60 200.80,105.60 201.60,111.20"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,109.20 196.80,109.20" outlineShape="203.30,111.20 196.70,111.20 196.58,108.76 196.06,107.20 203.94,107.20 203.42,108.76"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1D1 D1C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,96.80 209.20,103.20" outlineShape="211.20,96.70 211.20,103.30 208.76,103.42 207.20,103.94 207.20,96.06 208.76,96.58"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,90.80 203.20,90.80" outlineShape="196.70,88.80 203.30,88.80 203.42,91.24 203.94,92.80 196.06,92.80 196.58,91.24"/>
    </edge>
    <edge id=":C1_c3" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,103.20 190.80,96.80" outlineShape="188.80,103.30 188.80,96.70 191.24,96.58 192.80,96.06 192.80,103.94 191.24,103.42"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,103.20 188.80,105.20 194.80,111.20 196.80,111.20 196.58,108.76 195.91,106.76 194.80,105.20 193.24,104.09 191.24,103.42"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,111.20 205.20,111.20 211.20,105.20 211.20,103.20 208.76,103.42 206.76,104.09 205.20,105.20 204.09,106.76 203.42,108.76"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,96.80 211.20,94.80 205.20,88.80 203.20,88.80 203.42,91.24 204.09,93.24 205.20,94.80 206.76,95.91 208.76,96.58"/>
    </edge>
    <edge id=":C1_w3" function="walkingarea">
        <lane id=":C1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,88.80 194.80,88.80 188.80,94.80 188.80,96.80 191.24,96.58 193.24,95.91 194.80,94.80 195.91,93.24 196.58,91.24"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,211.20 197.80,207.00 196.00,204.00 193.00,202.20 192.80,202.17"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,211.20 198.40,188.80"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,211.20 199.11,206.24"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,202.17 188.80,201.60"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,206.24 199.20,205.60 201.60,201.60 205.60,199.20 211.20,198.40"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,201.60 207.00,202.20 204.00,204.00 202.20,207.00 202.17,207.20"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,201.60 188.80,201.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,201.60 206.24,200.89"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,207.20 201.60,211.20"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,200.89 205.60,200.80 201.60,198.40 199.20,194.40 198.40,188.80"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,188.80 202.20,193.00 204.00,196.00 207.00,197.80 207.20,197.83"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,188.80 201.60,211.20"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,188.80 200.89,193.76"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,197.83 211.20,198.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,193.76 200.80,194.40 198.40,198.40 194.40,200.80 188.80,201.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,198.40 193.00,197.80 196.00,196.00 197.80,193.00 197.83,192.80"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,198.40 211.20,198.40"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,198.40 193.76,199.11"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,192.80 198.40,188.80"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,199.11 194.40,199.20 198.40,201.60 200.80,205.60 201.60,211.20"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C3 C3C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,209.20 196.80,209.20" outlineShape="203.30,211.20 196.70,211.20 196.58,208.76 196.06,207.20 203.94,207.20 203.42,208.76"/>
    </edge>
    <edge id=":C2_c1" function="crossing" crossingEdges="C2D2 D2C2">
        <lane id=":C2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,196.80 209.20,203.20" outlineShape="211.20,196.70 211.20,203.30 208.76,203.42 207.20,203.94 207.20,196.06 208.76,196.58"/>
    </edge>
    <edge id=":C2_c2" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,190.80 203.20,190.80" outlineShape="196.70,188.80 203.30,188.80 203.42,191.24 203.94,192.80 196.06,192.80 196.58,191.24"/>
    </edge>
    <edge id=":C2_c3" function="crossing" crossingEdges="C2B2 B2C2">
        <lane id=":C2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,203.20 190.80,196.80" outlineShape="188.80,203.30 188.80,196.70 191.24,196.58 192.80,196.06 192.80,203.94 191.24,203.42"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,203.20 188.80,205.20 194.80,211.20 196.80,211.20 196.58,208.76 195.91,206.76 194.80,205.20 193.24,204.09 191.24,203.42"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,211.20 205.20,211.20 211.20,205.20 211.20,203.20 208.76,203.42 206.76,204.09 205.20,205.20 204.09,206.76 203.42,208.76"/>
    </edge>
    <edge id=":C2_w2" function="walkingarea">
        <lane id=":C2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,196.80 211.20,194.80 205.20,188.80 203.20,188.80 203.42,191.24 204.09,193.24 205.20,194.80 206.76,195.91 208.76,196.58"/>
    </edge>
    <edge id=":C2_w3" function="walkingarea">
        <lane id=":C2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,188.80 194.80,188.80 188.80,194.80 188.80,196.80 191.24,196.58 193.24,195.91 194.80,194.80 195.91,193.24 196.58,191.24"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="198.40,311.20 197.80,307.00 196.00,304.00 193.00,302.20 192.80,302.17"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="198.40,311.20 198.40,288.80"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="198.40,311.20 199.11,306.24"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="192.80,302.17 188.80,301.60"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="199.11,306.24 199.20,305.60 201.60,301.60 205.60,299.20 211.20,298.40"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="211.20,301.60 207.00,302.20 204.00,304.00 202.20,307.00 202.17,307.20"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,301.60 188.80,301.60"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,301.60 206.24,300.89"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="202.17,307.20 201.60,311.20"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,300.89 205.60,300.80 201.60,298.40 199.20,294.40 198.40,288.80"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,288.80 202.20,293.00 204.00,296.00 207.00,297.80 207.20,297.83"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="201.60,288.80 201.60,311.20"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="201.60,288.80 200.89,293.76"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,297.83 211.20,298.40"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="200.89,293.76 200.80,294.40 198.40,298.40 194.40,300.80 188.80,301.60"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,298.40 193.00,297.80 196.00,296.00 197.80,293.00 197.83,292.80"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,298.40 211.20,298.40"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="188.80,298.40 193.76,299.11"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,292.80 198.40,288.80"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="193.76,299.11 194.40,299.20 198.40,301.60 200.80,305.60 201.60,311.20"/>
    </edge>
    <edge id=":C3_c0" function="crossing" crossingEdges="C3C4 C4C3">
        <lane id=":C3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,309.20 196.80,309.20" outlineShape="203.30,311.20 196.70,311.20 196.58,308.76 196.06,307.20 203.94,307.20 203.42,308.76"/>
    </edge>
    <edge id=":C3_c1" function="crossing" crossingEdges="C3D3 D3C3">
        <lane id=":C3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,296.80 209.20,303.20" outlineShape="211.20,296.80 211.20,303.20 208.76,303.42 207.20,303.94 207.20,296.06 208.76,296.58"/>
    </edge>
    <edge id=":C3_c2" function="crossing" crossingEdges="C3C2 C2C3">
        <lane id=":C3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,290.80 203.20,290.80" outlineShape="196.70,288.80 203.30,288.80 203.42,291.24 203.94,292.80 196.06,292.80 196.58,291.24"/>
    </edge>
    <edge id=":C3_c3" function="crossing" crossingEdges="C3B3 B3C3">
        <lane id=":C3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,303.20 190.80,296.80" outlineShape="188.80,303.20 188.80,296.80 191.24,296.58 192.80,296.06 192.80,303.94 191.24,303.42"/>
    </edge>
    <edge id=":C3_w0" function="walkingarea">
        <lane id=":C3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="188.80,303.20 188.80,305.20 194.80,311.20 196.80,311.20 196.58,308.76 195.91,306.76 194.80,305.20 193.24,304.09 191.24,303.42"/>
    </edge>
    <edge id=":C3_w1" function="walkingarea">
        <lane id=":C3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="203.20,311.20 205.20,311.20 211.20,305.20 211.20,303.20 208.76,303.42 206.76,304.09 205.20,305.20 204.09,306.76 203.42,308.76"/>
    </edge>
    <edge id=":C3_w2" function="walkingarea">
        <lane id=":C3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,296.80 211.20,294.80 205.20,288.80 203.20,288.80 203.42,291.24 204.09,293.24 205.20,294.80 206.76,295.91 208.76,296.58"/>
    </edge>
    <edge id=":C3_w3" function="walkingarea">
        <lane id=":C3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,288.80 194.80,288.80 188.80,294.80 188.80,296.80 191.24,296.58 193.24,295.91 194.80,294.80 195.91,293.24 196.58,291.24"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="211.20,401.60 188.80,401.60"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="211.20,401.60 206.24,400.89"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="206.24,400.89 205.60,400.80 201.60,398.40 199.20,394.40 198.40,388.80"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="201.60,388.80 202.20,393.00 204.00,396.00 207.00,397.80 207.20,397.83"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="201.60,388.80 200.80,394.40 198.40,398.40 194.40,400.80 192.80,401.03"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="207.20,397.83 211.20,398.40"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="192.80,401.03 188.80,401.60"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="188.80,398.40 193.00,397.80 196.00,396.00 197.80,393.00 197.83,392.80"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="188.80,398.40 211.20,398.40"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="197.83,392.80 198.40,388.80"/>
    </edge>
    <edge id=":C4_c0" function="crossing" crossingEdges="C4D4 D4C4">
        <lane id=":C4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="209.20,396.80 209.20,403.20" outlineShape="211.20,396.80 211.20,403.20 207.20,403.20 207.20,396.06 208.76,396.58"/>
    </edge>
    <edge id=":C4_c1" function="crossing" crossingEdges="C4C3 C3C4">
        <lane id=":C4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,390.80 203.20,390.80" outlineShape="196.70,388.80 203.30,388.80 203.42,391.24 203.94,392.80 196.06,392.80 196.58,391.24"/>
    </edge>
    <edge id=":C4_c2" function="crossing" crossingEdges="C4B4 B4C4">
        <lane id=":C4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="190.80,403.20 190.80,396.80" outlineShape="188.80,403.20 188.80,396.80 191.24,396.58 192.80,396.06 192.80,403.20"/>
    </edge>
    <edge id=":C4_w0" function="walkingarea">
        <lane id=":C4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="192.80,403.20 188.80,403.20 188.80,405.20 211.20,405.20 211.20,403.20 207.20,403.20"/>
    </edge>
    <edge id=":C4_w1" function="walkingarea">
        <lane id=":C4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="211.20,396.80 211.20,394.80 205.20,388.80 203.20,388.80 203.42,391.24 204.09,393.24 205.20,394.80 206.76,395.91 208.76,396.58"/>
    </edge>
    <edge id=":C4_w2" function="walkingarea">
        <lane id=":C4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="196.80,388.80 194.80,388.80 188.80,394.80 188.80,396.80 191.24,396.58 193.24,395.91 194.80,394.80 195.91,393.24 196.58,391.24"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,11.20 297.80,7.00 296.00,4.00 293.00,2.20 292.80,2.17"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="298.40,11.20 299.20,5.60 301.60,1.60 305.60,-0.80 307.20,-1.03"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,2.17 288.80,1.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="307.20,-1.03 311.20,-1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,1.60 307.00,2.20 304.00,4.00 302.20,7.00 302.17,7.20"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,1.60 288.80,1.60"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,7.20 301.60,11.20"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,-1.60 311.20,-1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,-1.60 293.76,-0.89"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,-0.89 294.40,-0.80 298.40,1.60 300.80,5.60 301.60,11.20"/>
    </edge>
    <edge id=":D0_c0" function="crossing" crossingEdges="D0D1 D1D0">
        <lane id=":D0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,9.20 296.80,9.20" outlineShape="303.20,11.20 296.80,11.20 296.58,8.76 296.06,7.20 303.94,7.20 303.42,8.76"/>
    </edge>
    <edge id=":D0_c1" function="crossing" crossingEdges="D0E0 E0D0">
        <lane id=":D0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,-3.20 309.20,3.20" outlineShape="311.20,-3.20 311.20,3.30 311.20,3.20 308.76,3.42 307.20,3.94 307.20,-3.20"/>
    </edge>
    <edge id=":D0_c2" function="crossing" crossingEdges="D0C0 C0D0">
        <lane id=":D0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,3.20 290.80,-3.20" outlineShape="288.80,3.20 288.80,-3.20 292.80,-3.20 292.80,3.94 291.24,3.42"/>
    </edge>
    <edge id=":D0_w0" function="walkingarea">
        <lane id=":D0_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,3.20 288.80,5.20 294.80,11.20 296.80,11.20 296.58,8.76 295.91,6.76 294.80,5.20 293.24,4.09 291.24,3.42"/>
    </edge>
    <edge id=":D0_w1" function="walkingarea">
        <lane id=":D0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,11.20 305.20,11.20 311.20,5.20 311.20,3.20 308.76,3.42 306.76,4.09 305.20,5.20 304.09,6.76 303.42,8.76"/>
    </edge>
    <edge id=":D0_w2" function="walkingarea">
        <lane id=":D0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="307.20,-3.20 311.20,-3.20 311.20,-5.20 288.80,-5.20 288.80,-3.20 292.80,-3.20"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,111.20 297.80,107.00 296.00,104.00 293.00,102.20 292.80,102.17"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,111.20 298.40,88.80"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,111.20 299.11,106.24"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,102.17 288.80,101.60"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,106.24 299.20,105.60 301.60,101.60 305.60,99.20 311.20,98.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,101.60 307.00,102.20 304.00,104.00 302.20,107.00 302.17,107.20"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,101.60 288.80,101.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,101.60 306.24,100.89"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,107.20 301.60,111.20"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,100.89 305.60,100.80 301.60,98.40 299.20,94.40 298.40,88.80"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,88.80 302.20,93.00 304.00,96.00 307.00,97.80 307.20,97.83"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,88.80 301.60,111.20"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,88.80 300.89,93.76"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,97.83 311.20,98.40"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,93.76 300.80,94.40 298.40,98.40 294.40,100.80 288.80,101.60"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,98.40 293.00,97.80 296.00,96.00 297.80,93.00 297.83,92.80"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,98.40 311.20,98.40"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,98.40 293.76,99.11"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,92.80 298.40,88.80"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,99.11 294.40,99.20 298.40,101.60 300.80,105.60 301.60,111.20"/>
    </edge>
    <edge id=":D1_c0" function="crossing" crossingEdges="D1D2 D2D1">
        <lane id=":D1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,109.20 296.80,109.20" outlineShape="303.20,111.20 296.80,111.20 296.58,108.76 296.06,107.20 303.94,107.20 303.42,108.76"/>
    </edge>
    <edge id=":D1_c1" function="crossing" crossingEdges="D1E1 E1D1">
        <lane id=":D1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,96.80 309.20,103.20" outlineShape="311.20,96.70 311.20,103.30 308.76,103.42 307.20,103.94 307.20,96.06 308.76,96.58"/>
    </edge>
    <edge id=":D1_c2" function="crossing" crossingEdges="D1D0 D0D1">
        <lane id=":D1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,90.80 303.20,90.80" outlineShape="296.80,88.80 303.20,88.80 303.42,91.24 303.94,92.80 296.06,92.80 296.58,91.24"/>
    </edge>
    <edge id=":D1_c3" function="crossing" crossingEdges="D1C1 C1D1">
        <lane id=":D1_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,103.20 290.80,96.80" outlineShape="288.80,103.30 288.80,96.70 291.24,96.58 292.80,96.06 292.80,103.94 291.24,103.42"/>
    </edge>
    <edge id=":D1_w0" function="walkingarea">
        <lane id=":D1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,103.20 288.80,105.20 294.80,111.20 296.80,111.20 296.58,108.76 295.91,106.76 294.80,105.20 293.24,104.09 291.24,103.42"/>
    </edge>
    <edge id=":D1_w1" function="walkingarea">
        <lane id=":D1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,111.20 305.20,111.20 311.20,105.20 311.20,103.20 308.76,103.42 306.76,104.09 305.20,105.20 304.09,106.76 303.42,108.76"/>
    </edge>
    <edge id=":D1_w2" function="walkingarea">
        <lane id=":D1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,96.80 311.20,94.80 305.20,88.80 303.20,88.80 303.42,91.24 304.09,93.24 305.20,94.80 306.76,95.91 308.76,96.58"/>
    </edge>
    <edge id=":D1_w3" function="walkingarea">
        <lane id=":D1_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,88.80 294.80,88.80 288.80,94.80 288.80,96.80 291.24,96.58 293.24,95.91 294.80,94.80 295.91,93.24 296.58,91.24"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,211.20 297.80,207.00 296.00,204.00 293.00,202.20 292.80,202.17"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,211.20 298.40,188.80"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,211.20 299.11,206.24"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,202.17 288.80,201.60"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,206.24 299.20,205.60 301.60,201.60 305.60,199.20 311.20,198.40"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,201.60 307.00,202.20 304.00,204.00 302.20,207.00 302.17,207.20"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,201.60 288.80,201.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,201.60 306.24,200.89"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,207.20 301.60,211.20"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,200.89 305.60,200.80 301.60,198.40 299.20,194.40 298.40,188.80"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,188.80 302.20,193.00 304.00,196.00 307.00,197.80 307.20,197.83"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,188.80 301.60,211.20"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,188.80 300.89,193.76"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,197.83 311.20,198.40"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,193.76 300.80,194.40 298.40,198.40 294.40,200.80 288.80,201.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,198.40 293.00,197.80 296.00,196.00 297.80,193.00 297.83,192.80"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,198.40 311.20,198.40"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,198.40 293.76,199.11"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,192.80 298.40,188.80"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,199.11 294.40,199.20 298.40,201.60 300.80,205.60 301.60,211.20"/>
    </edge>
    <edge id=":D2_c0" function="crossing" crossingEdges="D2D3 D3D2">
        <lane id=":D2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,209.20 296.80,209.20" outlineShape="303.20,211.20 296.80,211.20 296.58,208.76 296.06,207.20 303.94,207.20 303.42,208.76"/>
    </edge>
    <edge id=":D2_c1" function="crossing" crossingEdges="D2E2 E2D2">
        <lane id=":D2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,196.80 309.20,203.20" outlineShape="311.20,196.70 311.20,203.30 308.76,203.42 307.20,203.94 307.20,196.06 308.76,196.58"/>
    </edge>
    <edge id=":D2_c2" function="crossing" crossingEdges="D2D1 D1D2">
        <lane id=":D2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,190.80 303.20,190.80" outlineShape="296.80,188.80 303.20,188.80 303.42,191.24 303.94,192.80 296.06,192.80 296.58,191.24"/>
    </edge>
    <edge id=":D2_c3" function="crossing" crossingEdges="D2C2 C2D2">
        <lane id=":D2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,203.20 290.80,196.80" outlineShape="288.80,203.30 288.80,196.70 291.24,196.58 292.80,196.06 292.80,203.94 291.24,203.42"/>
    </edge>
    <edge id=":D2_w0" function="walkingarea">
        <lane id=":D2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,203.20 288.80,205.20 294.80,211.20 296.80,211.20 296.58,208.76 295.91,206.76 294.80,205.20 293.24,204.09 291.24,203.42"/>
    </edge>
    <edge id=":D2_w1" function="walkingarea">
        <lane id=":D2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,211.20 305.20,211.20 311.20,205.20 311.20,203.20 308.76,203.42 306.76,204.09 305.20,205.20 304.09,206.76 303.42,208.76"/>
    </edge>
    <edge id=":D2_w2" function="walkingarea">
        <lane id=":D2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,196.80 311.20,194.80 305.20,188.80 303.20,188.80 303.42,191.24 304.09,193.24 305.20,194.80 306.76,195.91 308.76,196.58"/>
    </edge>
    <edge id=":D2_w3" function="walkingarea">
        <lane id=":D2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,188.80 294.80,188.80 288.80,194.80 288.80,196.80 291.24,196.58 293.24,195.91 294.80,194.80 295.91,193.24 296.58,191.24"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="298.40,311.20 297.80,307.00 296.00,304.00 293.00,302.20 292.80,302.17"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="298.40,311.20 298.40,288.80"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="298.40,311.20 299.11,306.24"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="292.80,302.17 288.80,301.60"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="299.11,306.24 299.20,305.60 301.60,301.60 305.60,299.20 311.20,298.40"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="311.20,301.60 307.00,302.20 304.00,304.00 302.20,307.00 302.17,307.20"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,301.60 288.80,301.60"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,301.60 306.24,300.89"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="302.17,307.20 301.60,311.20"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,300.89 305.60,300.80 301.60,298.40 299.20,294.40 298.40,288.80"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,288.80 302.20,293.00 304.00,296.00 307.00,297.80 307.20,297.83"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="301.60,288.80 301.60,311.20"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="301.60,288.80 300.89,293.76"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,297.83 311.20,298.40"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="300.89,293.76 300.80,294.40 298.40,298.40 294.40,300.80 288.80,301.60"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,298.40 293.00,297.80 296.00,296.00 297.80,293.00 297.83,292.80"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,298.40 311.20,298.40"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="288.80,298.40 293.76,299.11"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,292.80 298.40,288.80"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="293.76,299.11 294.40,299.20 298.40,301.60 300.80,305.60 301.60,311.20"/>
    </edge>
    <edge id=":D3_c0" function="crossing" crossingEdges="D3D4 D4D3">
        <lane id=":D3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="303.20,309.20 296.80,309.20" outlineShape="303.20,311.20 296.80,311.20 296.58,308.76 296.06,307.20 303.94,307.20 303.42,308.76"/>
    </edge>
    <edge id=":D3_c1" function="crossing" crossingEdges="D3E3 E3D3">
        <lane id=":D3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,296.80 309.20,303.20" outlineShape="311.20,296.80 311.20,303.20 308.76,303.42 307.20,303.94 307.20,296.06 308.76,296.58"/>
    </edge>
    <edge id=":D3_c2" function="crossing" crossingEdges="D3D2 D2D3">
        <lane id=":D3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,290.80 303.20,290.80" outlineShape="296.80,288.80 303.20,288.80 303.42,291.24 303.94,292.80 296.06,292.80 296.58,291.24"/>
    </edge>
    <edge id=":D3_c3" function="crossing" crossingEdges="D3C3 C3D3">
        <lane id=":D3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,303.20 290.80,296.80" outlineShape="288.80,303.20 288.80,296.80 291.24,296.58 292.80,296.06 292.80,303.94 291.24,303.42"/>
    </edge>
    <edge id=":D3_w0" function="walkingarea">
        <lane id=":D3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="288.80,303.20 288.80,305.20 294.80,311.20 296.80,311.20 296.58,308.76 295.91,306.76 294.80,305.20 293.24,304.09 291.24,303.42"/>
    </edge>
    <edge id=":D3_w1" function="walkingarea">
        <lane id=":D3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="303.20,311.20 305.20,311.20 311.20,305.20 311.20,303.20 308.76,303.42 306.76,304.09 305.20,305.20 304.09,306.76 303.42,308.76"/>
    </edge>
    <edge id=":D3_w2" function="walkingarea">
        <lane id=":D3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,296.80 311.20,294.80 305.20,288.80 303.20,288.80 303.42,291.24 304.09,293.24 305.20,294.80 306.76,295.91 308.76,296.58"/>
    </edge>
    <edge id=":D3_w3" function="walkingarea">
        <lane id=":D3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,288.80 294.80,288.80 288.80,294.80 288.80,296.80 291.24,296.58 293.24,295.91 294.80,294.80 295.91,293.24 296.58,291.24"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="311.20,401.60 288.80,401.60"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="311.20,401.60 306.24,400.89"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="306.24,400.89 305.60,400.80 301.60,398.40 299.20,394.40 298.40,388.80"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="301.60,388.80 302.20,393.00 304.00,396.00 307.00,397.80 307.20,397.83"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="301.60,388.80 300.80,394.40 298.40,398.40 294.40,400.80 292.80,401.03"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="307.20,397.83 311.20,398.40"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="292.80,401.03 288.80,401.60"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="288.80,398.40 293.00,397.80 296.00,396.00 297.80,393.00 297.83,392.80"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="288.80,398.40 311.20,398.40"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="297.83,392.80 298.40,388.80"/>
    </edge>
    <edge id=":D4_c0" function="crossing" crossingEdges="D4E4 E4D4">
        <lane id=":D4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="309.20,396.80 309.20,403.20" outlineShape="311.20,396.80 311.20,403.20 307.20,403.20 307.20,396.06 308.76,396.58"/>
    </edge>
    <edge id=":D4_c1" function="crossing" crossingEdges="D4D3 D3D4">
        <lane id=":D4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="296.80,390.80 303.20,390.80" outlineShape="296.80,388.80 303.20,388.80 303.42,391.24 303.94,392.80 296.06,392.80 296.58,391.24"/>
    </edge>
    <edge id=":D4_c2" function="crossing" crossingEdges="D4C4 C4D4">
        <lane id=":D4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="290.80,403.20 290.80,396.80" outlineShape="288.80,403.20 288.80,396.80 291.24,396.58 292.80,396.06 292.80,403.20"/>
    </edge>
    <edge id=":D4_w0" function="walkingarea">
        <lane id=":D4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="292.80,403.20 288.80,403.20 288.80,405.20 311.20,405.20 311.20,403.20 307.20,403.20"/>
    </edge>
    <edge id=":D4_w1" function="walkingarea">
        <lane id=":D4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="311.20,396.80 311.20,394.80 305.20,388.80 303.20,388.80 303.42,391.24 304.09,393.24 305.20,394.80 306.76,395.91 308.76,396.58"/>
    </edge>
    <edge id=":D4_w2" function="walkingarea">
        <lane id=":D4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="296.80,388.80 294.80,388.80 288.80,394.80 288.80,396.80 291.24,396.58 293.24,395.91 294.80,394.80 295.91,393.24 296.58,391.24"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="398.40,5.20 398.18,3.62 397.50,2.50 396.38,1.83 394.80,1.60"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" disallow="pedestrian" speed="7.10" length="6.77" shape="394.80,-1.60 397.78,-1.18 399.90,0.10 400.56,1.20"/>
    </edge>
    <edge id=":E0_2" function="internal">
        <lane id=":E0_2_0" index="0" disallow="pedestrian" speed="7.10" length="4.20" shape="400.56,1.20 401.18,2.22 401.60,5.20"/>
    </edge>
    <edge id=":E0_c0" function="crossing" crossingEdges="E0E1 E1E0">
        <lane id=":E0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,3.20 396.80,3.20" outlineShape="403.20,5.20 396.80,5.20 394.80,3.20 394.80,5.20 396.80,5.20 396.80,1.20 403.20,1.20 404.64,1.20 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="394.80,3.20 394.80,5.20 396.80,5.20 396.74,4.59 396.58,4.09 396.30,3.70 395.91,3.42 395.41,3.26"/>
    </edge>
    <edge id=":E0_w1" function="walkingarea">
        <lane id=":E0_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="403.20,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,111.20 397.80,107.00 396.00,104.00 393.00,102.20 392.80,102.17"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,111.20 398.40,88.80"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,102.17 388.80,101.60"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,88.80 401.60,111.20"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,88.80 400.89,93.76"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,93.76 400.80,94.40 398.40,98.40 394.40,100.80 388.80,101.60"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,98.40 393.00,97.80 396.00,96.00 397.80,93.00 397.83,92.80"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="388.80,98.40 394.40,99.20 398.40,101.60 400.80,105.60 401.03,107.20"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,92.80 398.40,88.80"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="401.03,107.20 401.60,111.20"/>
    </edge>
    <edge id=":E1_c0" function="crossing" crossingEdges="E1E2 E2E1">
        <lane id=":E1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,109.20 396.80,109.20" outlineShape="403.20,111.20 396.80,111.20 396.58,108.76 396.06,107.20 403.20,107.20"/>
    </edge>
    <edge id=":E1_c1" function="crossing" crossingEdges="E1E0 E0E1">
        <lane id=":E1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,90.80 403.20,90.80" outlineShape="396.80,88.80 403.20,88.80 403.20,92.80 396.06,92.80 396.58,91.24"/>
    </edge>
    <edge id=":E1_c2" function="crossing" crossingEdges="E1D1 D1E1">
        <lane id=":E1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,103.20 390.80,96.80" outlineShape="388.80,103.30 388.80,96.70 391.24,96.58 392.80,96.06 392.80,103.94 391.24,103.42"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,103.20 388.80,105.20 394.80,111.20 396.80,111.20 396.58,108.76 395.91,106.76 394.80,105.20 393.24,104.09 391.24,103.42"/>
    </edge>
    <edge id=":E1_w1" function="walkingarea">
        <lane id=":E1_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="403.20,107.20 403.20,111.20 405.20,111.20 405.20,88.80 403.20,88.80 403.20,92.80"/>
    </edge>
    <edge id=":E1_w2" function="walkingarea">
        <lane id=":E1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,88.80 394.80,88.80 388.80,94.80 388.80,96.80 391.24,96.58 393.24,95.91 394.80,94.80 395.91,93.24 396.58,91.24"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,211.20 397.80,207.00 396.00,204.00 393.00,202.20 392.80,202.17"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,211.20 398.40,188.80"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,202.17 388.80,201.60"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,188.80 401.60,211.20"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,188.80 400.89,193.76"/>
    </edge>
    <edge id=":E2_7" function="internal">
        <lane id=":E2_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,193.76 400.80,194.40 398.40,198.40 394.40,200.80 388.80,201.60"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,198.40 393.00,197.80 396.00,196.00 397.80,193.00 397.83,192.80"/>
    </edge>
    <edge id=":E2_5" function="internal">
        <lane id=":E2_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="388.80,198.40 394.40,199.20 398.40,201.60 400.80,205.60 401.03,207.20"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,192.80 398.40,188.80"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="401.03,207.20 401.60,211.20"/>
    </edge>
    <edge id=":E2_c0" function="crossing" crossingEdges="E2E3 E3E2">
        <lane id=":E2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,209.20 396.80,209.20" outlineShape="403.20,211.20 396.80,211.20 396.58,208.76 396.06,207.20 403.20,207.20"/>
    </edge>
    <edge id=":E2_c1" function="crossing" crossingEdges="E2E1 E1E2">
        <lane id=":E2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,190.80 403.20,190.80" outlineShape="396.80,188.80 403.20,188.80 403.20,192.80 396.06,192.80 396.58,191.24"/>
    </edge>
    <edge id=":E2_c2" function="crossing" crossingEdges="E2D2 D2E2">
        <lane id=":E2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,203.20 390.80,196.80" outlineShape="388.80,203.30 388.80,196.70 391.24,196.58 392.80,196.06 392.80,203.94 391.24,203.42"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,203.20 388.80,205.20 394.80,211.20 396.80,211.20 396.58,208.76 395.91,206.76 394.80,205.20 393.24,204.09 391.24,203.42"/>
    </edge>
    <edge id=":E2_w1" function="walkingarea">
        <lane id=":E2_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="403.20,207.20 403.20,211.20 405.20,211.20 405.20,188.80 403.20,188.80 403.20,192.80"/>
    </edge>
    <edge id=":E2_w2" function="walkingarea">
        <lane id=":E2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,188.80 394.80,188.80 388.80,194.80 388.80,196.80 391.24,196.58 393.24,195.91 394.80,194.80 395.91,193.24 396.58,191.24"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="398.40,311.20 397.80,307.00 396.00,304.00 393.00,302.20 392.80,302.17"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="398.40,311.20 398.40,288.80"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="392.80,302.17 388.80,301.60"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="401.60,288.80 401.60,311.20"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="401.60,288.80 400.89,293.76"/>
    </edge>
    <edge id=":E3_7" function="internal">
        <lane id=":E3_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="400.89,293.76 400.80,294.40 398.40,298.40 394.40,300.80 388.80,301.60"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="388.80,298.40 393.00,297.80 396.00,296.00 397.80,293.00 397.83,292.80"/>
    </edge>
    <edge id=":E3_5" function="internal">
        <lane id=":E3_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="388.80,298.40 394.40,299.20 398.40,301.60 400.80,305.60 401.03,307.20"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="397.83,292.80 398.40,288.80"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="401.03,307.20 401.60,311.20"/>
    </edge>
    <edge id=":E3_c0" function="crossing" crossingEdges="E3E4 E4E3">
        <lane id=":E3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,309.20 396.80,309.20" outlineShape="403.20,311.20 396.80,311.20 396.58,308.76 396.06,307.20 403.20,307.20"/>
    </edge>
    <edge id=":E3_c1" function="crossing" crossingEdges="E3E2 E2E3">
        <lane id=":E3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,290.80 403.20,290.80" outlineShape="396.80,288.80 403.20,288.80 403.20,292.80 396.06,292.80 396.58,291.24"/>
    </edge>
    <edge id=":E3_c2" function="crossing" crossingEdges="E3D3 D3E3">
        <lane id=":E3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.80,303.20 390.80,296.80" outlineShape="388.80,303.20 388.80,296.80 391.24,296.58 392.80,296.06 392.80,303.94 391.24,303.42"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="388.80,303.20 388.80,305.20 394.80,311.20 396.80,311.20 396.58,308.76 395.91,306.76 394.80,305.20 393.24,304.09 391.24,303.42"/>
    </edge>
    <edge id=":E3_w1" function="walkingarea">
        <lane id=":E3_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="403.20,307.20 403.20,311.20 405.20,311.20 405.20,288.80 403.20,288.80 403.20,292.80"/>
    </edge>
    <edge id=":E3_w2" function="walkingarea">
        <lane id=":E3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="396.80,288.80 394.80,288.80 388.80,294.80 388.80,296.80 391.24,296.58 393.24,295.91 394.80,294.80 395.91,293.24 396.58,291.24"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="401.60,394.80 401.18,397.78 399.90,399.90 397.78,401.18 394.80,401.60"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="394.80,398.40 396.38,398.18 397.50,397.50 398.17,396.38 398.40,394.80"/>
    </edge>
    <edge id=":E4_c0" function="crossing" crossingEdges="E4E3 E3E4">
        <lane id=":E4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,396.80 403.20,396.80" outlineShape="396.80,394.80 403.20,394.80 404.64,398.80 404.91,397.98 405.20,394.80 403.20,394.80 403.20,398.80 396.80,398.80 394.80,396.80 395.41,396.74 395.91,396.58 396.30,396.30 396.58,395.91 396.74,395.41"/>
    </edge>
    <edge id=":E4_w0" function="walkingarea">
        <lane id=":E4_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="394.80,403.20 394.80,405.20 397.98,404.91 400.58,404.04 402.60,402.60 404.04,400.58 404.91,397.98 405.20,394.80 403.20,394.80 402.97,397.37 402.27,399.47 401.10,401.10 399.47,402.27 397.37,402.97"/>
    </edge>
    <edge id=":E4_w1" function="walkingarea">
        <lane id=":E4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="396.80,394.80 394.80,394.80 394.80,396.80 395.41,396.74 395.91,396.58 396.30,396.30 396.58,395.91 396.74,395.41"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="4.20,5.20 4.20,88.80"/>
        <lane id="A0A1_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="1.60,5.20 1.60,88.80"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="5.20,-4.20 88.80,-4.20"/>
        <lane id="A0B0_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="5.20,-1.60 88.80,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="-4.20,88.80 -4.20,5.20"/>
        <lane id="A1A0_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="-1.60,88.80 -1.60,5.20"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="4.20,111.20 4.20,188.80"/>
        <lane id="A1A2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="1.60,111.20 1.60,188.80"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,95.80 88.80,95.80"/>
        <lane id="A1B1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,98.40 88.80,98.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="-4.20,188.80 -4.20,111.20"/>
        <lane id="A2A1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="-1.60,188.80 -1.60,111.20"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="4.20,211.20 4.20,288.80"/>
        <lane id="A2A3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="1.60,211.20 1.60,288.80"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,195.80 88.80,195.80"/>
        <lane id="A2B2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,198.40 88.80,198.40"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="-4.20,288.80 -4.20,211.20"/>
        <lane id="A3A2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="-1.60,288.80 -1.60,211.20"/>
    </edge>
    <edge id="A3A4" from="A3" to="A4" priority="-1">
        <lane id="A3A4_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="4.20,311.20 4.20,394.80"/>
        <lane id="A3A4_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="1.60,311.20 1.60,394.80"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="11.20,295.80 88.80,295.80"/>
        <lane id="A3B3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="11.20,298.40 88.80,298.40"/>
    </edge>
    <edge id="A4A3" from="A4" to="A3" priority="-1">
        <lane id="A4A3_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="-4.20,394.80 -4.20,311.20"/>
        <lane id="A4A3_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="-1.60,394.80 -1.60,311.20"/>
    </edge>
    <edge id="A4B4" from="A4" to="B4" priority="-1">
        <lane id="A4B4_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="5.20,395.80 88.80,395.80"/>
        <lane id="A4B4_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="5.20,398.40 88.80,398.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="88.80,4.20 5.20,4.20"/>
        <lane id="B0A0_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="88.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,11.20 104.20,88.80"/>
        <lane id="B0B1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,11.20 101.60,88.80"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,-4.20 188.80,-4.20"/>
        <lane id="B0C0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,-1.60 188.80,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,104.20 11.20,104.20"/>
        <lane id="B1A1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,101.60 11.20,101.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,88.80 95.80,11.20"/>
        <lane id="B1B0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,88.80 98.40,11.20"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,111.20 104.20,188.80"/>
        <lane id="B1B2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,111.20 101.60,188.80"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,95.80 188.80,95.80"/>
        <lane id="B1C1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,98.40 188.80,98.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,204.20 11.20,204.20"/>
        <lane id="B2A2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,201.60 11.20,201.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,188.80 95.80,111.20"/>
        <lane id="B2B1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,188.80 98.40,111.20"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,211.20 104.20,288.80"/>
        <lane id="B2B3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,211.20 101.60,288.80"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,195.80 188.80,195.80"/>
        <lane id="B2C2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,198.40 188.80,198.40"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="88.80,304.20 11.20,304.20"/>
        <lane id="B3A3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="88.80,301.60 11.20,301.60"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,288.80 95.80,211.20"/>
        <lane id="B3B2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,288.80 98.40,211.20"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="104.20,311.20 104.20,388.80"/>
        <lane id="B3B4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="101.60,311.20 101.60,388.80"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,295.80 188.80,295.80"/>
        <lane id="B3C3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,298.40 188.80,298.40"/>
    </edge>
    <edge id="B4A4" from="B4" to="A4" priority="-1">
        <lane id="B4A4_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="88.80,404.20 5.20,404.20"/>
        <lane id="B4A4_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="88.80,401.60 5.20,401.60"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="95.80,388.80 95.80,311.20"/>
        <lane id="B4B3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="98.40,388.80 98.40,311.20"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="111.20,395.80 188.80,395.80"/>
        <lane id="B4C4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="111.20,398.40 188.80,398.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,4.20 111.20,4.20"/>
        <lane id="C0B0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,1.60 111.20,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,11.20 204.20,88.80"/>
        <lane id="C0C1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,11.20 201.60,88.80"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,-4.20 288.80,-4.20"/>
        <lane id="C0D0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,-1.60 288.80,-1.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,104.20 111.20,104.20"/>
        <lane id="C1B1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,101.60 111.20,101.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,88.80 195.80,11.20"/>
        <lane id="C1C0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,88.80 198.40,11.20"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,111.20 204.20,188.80"/>
        <lane id="C1C2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,111.20 201.60,188.80"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,95.80 288.80,95.80"/>
        <lane id="C1D1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,98.40 288.80,98.40"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,204.20 111.20,204.20"/>
        <lane id="C2B2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,201.60 111.20,201.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,188.80 195.80,111.20"/>
        <lane id="C2C1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,188.80 198.40,111.20"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,211.20 204.20,288.80"/>
        <lane id="C2C3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,211.20 201.60,288.80"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,195.80 288.80,195.80"/>
        <lane id="C2D2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,198.40 288.80,198.40"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,304.20 111.20,304.20"/>
        <lane id="C3B3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,301.60 111.20,301.60"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,288.80 195.80,211.20"/>
        <lane id="C3C2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,288.80 198.40,211.20"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="204.20,311.20 204.20,388.80"/>
        <lane id="C3C4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="201.60,311.20 201.60,388.80"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,295.80 288.80,295.80"/>
        <lane id="C3D3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,298.40 288.80,298.40"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="188.80,404.20 111.20,404.20"/>
        <lane id="C4B4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="188.80,401.60 111.20,401.60"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="195.80,388.80 195.80,311.20"/>
        <lane id="C4C3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="198.40,388.80 198.40,311.20"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="211.20,395.80 288.80,395.80"/>
        <lane id="C4D4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="211.20,398.40 288.80,398.40"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,4.20 211.20,4.20"/>
        <lane id="D0C0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,1.60 211.20,1.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,11.20 304.20,88.80"/>
        <lane id="D0D1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,11.20 301.60,88.80"/>
    </edge>
    <edge id="D0E0" from="D0" to="E0" priority="-1">
        <lane id="D0E0_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="311.20,-4.20 394.80,-4.20"/>
        <lane id="D0E0_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="311.20,-1.60 394.80,-1.60"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,104.20 211.20,104.20"/>
        <lane id="D1C1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,101.60 211.20,101.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,88.80 295.80,11.20"/>
        <lane id="D1D0_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,88.80 298.40,11.20"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,111.20 304.20,188.80"/>
        <lane id="D1D2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,111.20 301.60,188.80"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,95.80 388.80,95.80"/>
        <lane id="D1E1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,98.40 388.80,98.40"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,204.20 211.20,204.20"/>
        <lane id="D2C2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,201.60 211.20,201.60"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,188.80 295.80,111.20"/>
        <lane id="D2D1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,188.80 298.40,111.20"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,211.20 304.20,288.80"/>
        <lane id="D2D3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,211.20 301.60,288.80"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,195.80 388.80,195.80"/>
        <lane id="D2E2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,198.40 388.80,198.40"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,304.20 211.20,304.20"/>
        <lane id="D3C3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,301.60 211.20,301.60"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,288.80 295.80,211.20"/>
        <lane id="D3D2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,288.80 298.40,211.20"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="304.20,311.20 304.20,388.80"/>
        <lane id="D3D4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="301.60,311.20 301.60,388.80"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="311.20,295.80 388.80,295.80"/>
        <lane id="D3E3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="311.20,298.40 388.80,298.40"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="288.80,404.20 211.20,404.20"/>
        <lane id="D4C4_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="288.80,401.60 211.20,401.60"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="295.80,388.80 295.80,311.20"/>
        <lane id="D4D3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="298.40,388.80 298.40,311.20"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="311.20,395.80 394.80,395.80"/>
        <lane id="D4E4_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="311.20,398.40 394.80,398.40"/>
    </edge>
    <edge id="E0D0" from="E0" to="D0" priority="-1">
        <lane id="E0D0_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="394.80,4.20 311.20,4.20"/>
        <lane id="E0D0_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="394.80,1.60 311.20,1.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E1" priority="-1">
        <lane id="E0E1_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="404.20,5.20 404.20,88.80"/>
        <lane id="E0E1_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="401.60,5.20 401.60,88.80"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,104.20 311.20,104.20"/>
        <lane id="E1D1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,101.60 311.20,101.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E0" priority="-1">
        <lane id="E1E0_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="395.80,88.80 395.80,5.20"/>
        <lane id="E1E0_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="398.40,88.80 398.40,5.20"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,111.20 404.20,188.80"/>
        <lane id="E1E2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,111.20 401.60,188.80"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,204.20 311.20,204.20"/>
        <lane id="E2D2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,201.60 311.20,201.60"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,188.80 395.80,111.20"/>
        <lane id="E2E1_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,188.80 398.40,111.20"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="404.20,211.20 404.20,288.80"/>
        <lane id="E2E3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="401.60,211.20 401.60,288.80"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="388.80,304.20 311.20,304.20"/>
        <lane id="E3D3_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="388.80,301.60 311.20,301.60"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" allow="pedestrian" speed="11.11" length="77.60" width="2.00" shape="395.80,288.80 395.80,211.20"/>
        <lane id="E3E2_1" index="1" disallow="pedestrian" speed="11.11" length="77.60" shape="398.40,288.80 398.40,211.20"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="404.20,311.20 404.20,394.80"/>
        <lane id="E3E4_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="401.60,311.20 401.60,394.80"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="394.80,404.20 311.20,404.20"/>
        <lane id="E4D4_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="394.80,401.60 311.20,401.60"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" allow="pedestrian" speed="11.11" length="83.60" width="2.00" shape="395.80,394.80 395.80,311.20"/>
        <lane id="E4E3_1" index="1" disallow="pedestrian" speed="11.11" length="83.60" shape="398.40,394.80 398.40,311.20"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="15" state="Grr"/>
        <phase duration="3"  state="yrr"/>
        <phase duration="10" state="rgG"/>
        <phase duration="5"  state="rgr"/>
        <phase duration="3"  state="ryr"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="A3" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="A4" type="static" programID="0" offset="0">
        <phase duration="15" state="Grr"/>
        <phase duration="3"  state="yrr"/>
        <phase duration="10" state="rgG"/>
        <phase duration="5"  state="rgr"/>
        <phase duration="3"  state="ryr"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B2" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B3" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="B4" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C2" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C3" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="C4" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D2" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D3" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="D4" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="15" state="Grr"/>
        <phase duration="3"  state="yrr"/>
        <phase duration="10" state="rgG"/>
        <phase duration="5"  state="rgr"/>
        <phase duration="3"  state="ryr"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="E2" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="E3" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="E4" type="static" programID="0" offset="0">
        <phase duration="15" state="Grr"/>
        <phase duration="3"  state="yrr"/>
        <phase duration="10" state="rgG"/>
        <phase duration="5"  state="rgr"/>
        <phase duration="3"  state="ryr"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 :A0_w1_0" intLanes=":A0_0_0 :A0_1_0 :A0_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02" radius="6.00">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="0.00" y="100.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_5_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-5.20,111.20 5.20,111.20 5.87,107.87 6.70,106.70 7.87,105.87 9.37,105.37 11.20,105.20 11.20,94.80 7.87,94.13 6.70,93.30 5.87,92.13 5.37,90.63 5.20,88.80 -5.20,88.80" radius="6.00">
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
    <junction id="A2" type="traffic_light" x="0.00" y="200.00" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 :A2_w1_0 :A2_w2_0 :A2_w0_0" intLanes=":A2_0_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_5_0 :A2_c0_0 :A2_c1_0 :A2_c2_0" shape="-5.20,211.20 5.20,211.20 5.87,207.87 6.70,206.70 7.87,205.87 9.37,205.37 11.20,205.20 11.20,194.80 7.87,194.13 6.70,193.30 5.87,192.13 5.37,190.63 5.20,188.80 -5.20,188.80" radius="6.00">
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
    <junction id="A3" type="traffic_light" x="0.00" y="300.00" incLanes="A4A3_0 A4A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 :A3_w1_0 :A3_w2_0 :A3_w0_0" intLanes=":A3_0_0 :A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_5_0 :A3_c0_0 :A3_c1_0 :A3_c2_0" shape="-5.20,311.20 5.20,311.20 5.87,307.87 6.70,306.70 7.87,305.87 9.37,305.37 11.20,305.20 11.20,294.80 7.87,294.13 6.70,293.30 5.87,292.13 5.37,290.63 5.20,288.80 -5.20,288.80" radius="6.00">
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
    <junction id="A4" type="traffic_light" x="0.00" y="400.00" incLanes="B4A4_0 B4A4_1 A3A4_0 A3A4_1 :A4_w1_0" intLanes=":A4_0_0 :A4_1_0 :A4_c0_0" shape="5.20,405.20 5.20,394.80 -5.20,394.80 -4.91,397.98 -4.04,400.58 -2.60,402.60 -0.58,404.04 2.02,404.91" radius="6.00">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_6_0 :B0_7_0 :B0_8_0 :B0_3_0 :B0_4_0 :B0_9_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="94.80,11.20 105.20,11.20 105.87,7.87 106.70,6.70 107.87,5.87 109.37,5.37 111.20,5.20 111.20,-5.20 88.80,-5.20 88.80,5.20 92.13,5.87 93.30,6.70 94.13,7.87 94.63,9.37" radius="6.00">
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
    <junction id="B1" type="traffic_light" x="100.00" y="100.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_12_0 :B1_1_0 :B1_13_0 :B1_14_0 :B1_4_0 :B1_15_0 :B1_16_0 :B1_7_0 :B1_17_0 :B1_18_0 :B1_10_0 :B1_19_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="94.80,111.20 105.20,111.20 105.87,107.87 106.70,106.70 107.87,105.87 109.37,105.37 111.20,105.20 111.20,94.80 107.87,94.13 106.70,93.30 105.87,92.13 105.37,90.63 105.20,88.80 94.80,88.80 94.13,92.13 93.30,93.30 92.13,94.13 90.63,94.63 88.80,94.80 88.80,105.20 92.13,105.87 93.30,106.70 94.13,107.87 94.63,109.37" radius="6.00">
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
    <junction id="B2" type="traffic_light" x="100.00" y="200.00" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1 :B2_w1_0 :B2_w2_0 :B2_w3_0 :B2_w0_0" intLanes=":B2_12_0 :B2_1_0 :B2_13_0 :B2_14_0 :B2_4_0 :B2_15_0 :B2_16_0 :B2_7_0 :B2_17_0 :B2_18_0 :B2_10_0 :B2_19_0 :B2_c0_0 :B2_c1_0 :B2_c2_0 :B2_c3_0" shape="94.80,211.20 105.20,211.20 105.87,207.87 106.70,206.70 107.87,205.87 109.37,205.37 111.20,205.20 111.20,194.80 107.87,194.13 106.70,193.30 105.87,192.13 105.37,190.63 105.20,188.80 94.80,188.80 94.13,192.13 93.30,193.30 92.13,194.13 90.63,194.63 88.80,194.80 88.80,205.20 92.13,205.87 93.30,206.70 94.13,207.87 94.63,209.37" radius="6.00">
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
    <junction id="B3" type="traffic_light" x="100.00" y="300.00" incLanes="B4B3_0 B4B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1 :B3_w1_0 :B3_w2_0 :B3_w3_0 :B3_w0_0" intLanes=":B3_12_0 :B3_1_0 :B3_13_0 :B3_14_0 :B3_4_0 :B3_15_0 :B3_16_0 :B3_7_0 :B3_17_0 :B3_18_0 :B3_10_0 :B3_19_0 :B3_c0_0 :B3_c1_0 :B3_c2_0 :B3_c3_0" shape="94.80,311.20 105.20,311.20 105.87,307.87 106.70,306.70 107.87,305.87 109.37,305.37 111.20,305.20 111.20,294.80 107.87,294.13 106.70,293.30 105.87,292.13 105.37,290.63 105.20,288.80 94.80,288.80 94.13,292.13 93.30,293.30 92.13,294.13 90.63,294.63 88.80,294.80 88.80,305.20 92.13,305.87 93.30,306.70 94.13,307.87 94.63,309.37" radius="6.00">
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
    <junction id="B4" type="traffic_light" x="100.00" y="400.00" incLanes="C4B4_0 C4B4_1 B3B4_0 B3B4_1 A4B4_0 A4B4_1 :B4_w1_0 :B4_w2_0 :B4_w0_0" intLanes=":B4_0_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_5_0 :B4_c0_0 :B4_c1_0 :B4_c2_0" shape="111.20,405.20 111.20,394.80 107.87,394.13 106.70,393.30 105.87,392.13 105.37,390.63 105.20,388.80 94.80,388.80 94.13,392.13 93.30,393.30 92.13,394.13 90.63,394.63 88.80,394.80 88.80,405.20" radius="6.00">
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
    <junction id="C0" type="traffic_light" x="200.00" y="0.00" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 B0C0_0 B0C0_1 :C0_w1_0 :C0_w2_0 :C0_w0_0" intLanes=":C0_6_0 :C0_7_0 :C0_8_0 :C0_3_0 :C0_4_0 :C0_9_0 :C0_c0_0 :C0_c1_0 :C0_c2_0" shape="194.80,11.20 205.20,11.20 205.87,7.87 206.70,6.70 207.87,5.87 209.37,5.37 211.20,5.20 211.20,-5.20 188.80,-5.20 188.80,5.20 192.13,5.87 193.30,6.70 194.13,7.87 194.63,9.37" radius="6.00">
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
    <junction id="C1" type="traffic_light" x="200.00" y="100.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1 :C1_w1_0 :C1_w2_0 :C1_w3_0 :C1_w0_0" intLanes=":C1_12_0 :C1_1_0 :C1_13_0 :C1_14_0 :C1_4_0 :C1_15_0 :C1_16_0 :C1_7_0 :C1_17_0 :C1_18_0 :C1_10_0 :C1_19_0 :C1_c0_0 :C1_c1_0 :C1_c2_0 :C1_c3_0" shape="194.80,111.20 205.20,111.20 205.87,107.87 206.70,106.70 207.87,105.87 209.37,105.37 211.20,105.20 211.20,94.80 207.87,94.13 206.70,93.30 205.87,92.13 205.37,90.63 205.20,88.80 194.80,88.80 194.13,92.13 193.30,93.30 192.13,94.13 190.63,94.63 188.80,94.80 188.80,105.20 192.13,105.87 193.30,106.70 194.13,107.87 194.63,109.37" radius="6.00">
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
    <junction id="C2" type="traffic_light" x="200.00" y="200.00" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 :C2_w1_0 :C2_w2_0 :C2_w3_0 :C2_w0_0" intLanes=":C2_12_0 :C2_1_0 :C2_13_0 :C2_14_0 :C2_4_0 :C2_15_0 :C2_16_0 :C2_7_0 :C2_17_0 :C2_18_0 :C2_10_0 :C2_19_0 :C2_c0_0 :C2_c1_0 :C2_c2_0 :C2_c3_0" shape="194.80,211.20 205.20,211.20 205.87,207.87 206.70,206.70 207.87,205.87 209.37,205.37 211.20,205.20 211.20,194.80 207.87,194.13 206.70,193.30 205.87,192.13 205.37,190.63 205.20,188.80 194.80,188.80 194.13,192.13 193.30,193.30 192.13,194.13 190.63,194.63 188.80,194.80 188.80,205.20 192.13,205.87 193.30,206.70 194.13,207.87 194.63,209.37" radius="6.00">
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
    <junction id="C3" type="traffic_light" x="200.00" y="300.00" incLanes="C4C3_0 C4C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1 :C3_w1_0 :C3_w2_0 :C3_w3_0 :C3_w0_0" intLanes=":C3_12_0 :C3_1_0 :C3_13_0 :C3_14_0 :C3_4_0 :C3_15_0 :C3_16_0 :C3_7_0 :C3_17_0 :C3_18_0 :C3_10_0 :C3_19_0 :C3_c0_0 :C3_c1_0 :C3_c2_0 :C3_c3_0" shape="194.80,311.20 205.20,311.20 205.87,307.87 206.70,306.70 207.87,305.87 209.37,305.37 211.20,305.20 211.20,294.80 207.87,294.13 206.70,293.30 205.87,292.13 205.37,290.63 205.20,288.80 194.80,288.80 194.13,292.13 193.30,293.30 192.13,294.13 190.63,294.63 188.80,294.80 188.80,305.20 192.13,305.87 193.30,306.70 194.13,307.87 194.63,309.37" radius="6.00">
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
    <junction id="C4" type="traffic_light" x="200.00" y="400.00" incLanes="D4C4_0 D4C4_1 C3C4_0 C3C4_1 B4C4_0 B4C4_1 :C4_w1_0 :C4_w2_0 :C4_w0_0" intLanes=":C4_0_0 :C4_6_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_5_0 :C4_c0_0 :C4_c1_0 :C4_c2_0" shape="211.20,405.20 211.20,394.80 207.87,394.13 206.70,393.30 205.87,392.13 205.37,390.63 205.20,388.80 194.80,388.80 194.13,392.13 193.30,393.30 192.13,394.13 190.63,394.63 188.80,394.80 188.80,405.20" radius="6.00">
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
    <junction id="D0" type="traffic_light" x="300.00" y="0.00" incLanes="D1D0_0 D1D0_1 E0D0_0 E0D0_1 C0D0_0 C0D0_1 :D0_w1_0 :D0_w2_0 :D0_w0_0" intLanes=":D0_6_0 :D0_7_0 :D0_8_0 :D0_3_0 :D0_4_0 :D0_9_0 :D0_c0_0 :D0_c1_0 :D0_c2_0" shape="294.80,11.20 305.20,11.20 305.87,7.87 306.70,6.70 307.87,5.87 309.37,5.37 311.20,5.20 311.20,-5.20 288.80,-5.20 288.80,5.20 292.13,5.87 293.30,6.70 294.13,7.87 294.63,9.37" radius="6.00">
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
    <junction id="D1" type="traffic_light" x="300.00" y="100.00" incLanes="D2D1_0 D2D1_1 E1D1_0 E1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1 :D1_w1_0 :D1_w2_0 :D1_w3_0 :D1_w0_0" intLanes=":D1_12_0 :D1_1_0 :D1_13_0 :D1_14_0 :D1_4_0 :D1_15_0 :D1_16_0 :D1_7_0 :D1_17_0 :D1_18_0 :D1_10_0 :D1_19_0 :D1_c0_0 :D1_c1_0 :D1_c2_0 :D1_c3_0" shape="294.80,111.20 305.20,111.20 305.87,107.87 306.70,106.70 307.87,105.87 309.37,105.37 311.20,105.20 311.20,94.80 307.87,94.13 306.70,93.30 305.87,92.13 305.37,90.63 305.20,88.80 294.80,88.80 294.13,92.13 293.30,93.30 292.13,94.13 290.63,94.63 288.80,94.80 288.80,105.20 292.13,105.87 293.30,106.70 294.13,107.87 294.63,109.37" radius="6.00">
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
    <junction id="D2" type="traffic_light" x="300.00" y="200.00" incLanes="D3D2_0 D3D2_1 E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 :D2_w1_0 :D2_w2_0 :D2_w3_0 :D2_w0_0" intLanes=":D2_12_0 :D2_1_0 :D2_13_0 :D2_14_0 :D2_4_0 :D2_15_0 :D2_16_0 :D2_7_0 :D2_17_0 :D2_18_0 :D2_10_0 :D2_19_0 :D2_c0_0 :D2_c1_0 :D2_c2_0 :D2_c3_0" shape="294.80,211.20 305.20,211.20 305.87,207.87 306.70,206.70 307.87,205.87 309.37,205.37 311.20,205.20 311.20,194.80 307.87,194.13 306.70,193.30 305.87,192.13 305.37,190.63 305.20,188.80 294.80,188.80 294.13,192.13 293.30,193.30 292.13,194.13 290.63,194.63 288.80,194.80 288.80,205.20 292.13,205.87 293.30,206.70 294.13,207.87 294.63,209.37" radius="6.00">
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
    <junction id="D3" type="traffic_light" x="300.00" y="300.00" incLanes="D4D3_0 D4D3_1 E3D3_0 E3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1 :D3_w1_0 :D3_w2_0 :D3_w3_0 :D3_w0_0" intLanes=":D3_12_0 :D3_1_0 :D3_13_0 :D3_14_0 :D3_4_0 :D3_15_0 :D3_16_0 :D3_7_0 :D3_17_0 :D3_18_0 :D3_10_0 :D3_19_0 :D3_c0_0 :D3_c1_0 :D3_c2_0 :D3_c3_0" shape="294.80,311.20 305.20,311.20 305.87,307.87 306.70,306.70 307.87,305.87 309.37,305.37 311.20,305.20 311.20,294.80 307.87,294.13 306.70,293.30 305.87,292.13 305.37,290.63 305.20,288.80 294.80,288.80 294.13,292.13 293.30,293.30 292.13,294.13 290.63,294.63 288.80,294.80 288.80,305.20 292.13,305.87 293.30,306.70 294.13,307.87 294.63,309.37" radius="6.00">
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
    <junction id="D4" type="traffic_light" x="300.00" y="400.00" incLanes="E4D4_0 E4D4_1 D3D4_0 D3D4_1 C4D4_0 C4D4_1 :D4_w1_0 :D4_w2_0 :D4_w0_0" intLanes=":D4_0_0 :D4_6_0 :D4_7_0 :D4_8_0 :D4_9_0 :D4_5_0 :D4_c0_0 :D4_c1_0 :D4_c2_0" shape="311.20,405.20 311.20,394.80 307.87,394.13 306.70,393.30 305.87,392.13 305.37,390.63 305.20,388.80 294.80,388.80 294.13,392.13 293.30,393.30 292.13,394.13 290.63,394.63 288.80,394.80 288.80,405.20" radius="6.00">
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
    <junction id="E0" type="traffic_light" x="400.00" y="0.00" incLanes="E1E0_0 E1E0_1 D0E0_0 D0E0_1 :E0_w1_0" intLanes=":E0_0_0 :E0_2_0 :E0_c0_0" shape="394.80,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20" radius="6.00">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="400.00" y="100.00" incLanes="E2E1_0 E2E1_1 E0E1_0 E0E1_1 D1E1_0 D1E1_1 :E1_w1_0 :E1_w2_0 :E1_w0_0" intLanes=":E1_6_0 :E1_1_0 :E1_2_0 :E1_7_0 :E1_8_0 :E1_9_0 :E1_c0_0 :E1_c1_0 :E1_c2_0" shape="394.80,111.20 405.20,111.20 405.20,88.80 394.80,88.80 394.13,92.13 393.30,93.30 392.13,94.13 390.63,94.63 388.80,94.80 388.80,105.20 392.13,105.87 393.30,106.70 394.13,107.87 394.63,109.37" radius="6.00">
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
    <junction id="E2" type="traffic_light" x="400.00" y="200.00" incLanes="E3E2_0 E3E2_1 E1E2_0 E1E2_1 D2E2_0 D2E2_1 :E2_w1_0 :E2_w2_0 :E2_w0_0" intLanes=":E2_6_0 :E2_1_0 :E2_2_0 :E2_7_0 :E2_8_0 :E2_9_0 :E2_c0_0 :E2_c1_0 :E2_c2_0" shape="394.80,211.20 405.20,211.20 405.20,188.80 394.80,188.80 394.13,192.13 393.30,193.30 392.13,194.13 390.63,194.63 388.80,194.80 388.80,205.20 392.13,205.87 393.30,206.70 394.13,207.87 394.63,209.37" radius="6.00">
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
    <junction id="E3" type="traffic_light" x="400.00" y="300.00" incLanes="E4E3_0 E4E3_1 E2E3_0 E2E3_1 D3E3_0 D3E3_1 :E3_w1_0 :E3_w2_0 :E3_w0_0" intLanes=":E3_6_0 :E3_1_0 :E3_2_0 :E3_7_0 :E3_8_0 :E3_9_0 :E3_c0_0 :E3_c1_0 :E3_c2_0" shape="394.80,311.20 405.20,311.20 405.20,288.80 394.80,288.80 394.13,292.13 393.30,293.30 392.13,294.13 390.63,294.63 388.80,294.80 388.80,305.20 392.13,305.87 393.30,306.70 394.13,307.87 394.63,309.37" radius="6.00">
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
    <junction id="E4" type="traffic_light" x="400.00" y="400.00" incLanes="E3E4_0 E3E4_1 D4E4_0 D4E4_1 :E4_w1_0" intLanes=":E4_0_0 :E4_1_0 :E4_c0_0" shape="405.20,394.80 394.80,394.80 394.80,405.20 397.98,404.91 400.58,404.04 402.60,402.60 404.04,400.58 404.91,397.98" radius="6.00">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>

    <junction id=":A1_6_0" type="internal" x="-0.89" y="106.24" incLanes=":A1_1_0 A0A1_1" intLanes=":A1_3_0 :A1_4_0 :A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_7_0" type="internal" x="2.17" y="107.20" incLanes=":A1_2_0" intLanes=":A1_5_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_8_0" type="internal" x="-1.03" y="92.80" incLanes=":A1_3_0" intLanes=":A1_0_0 :A1_1_0 :A1_5_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_9_0" type="internal" x="7.20" y="97.83" incLanes=":A1_4_0" intLanes=":A1_1_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A2_6_0" type="internal" x="-0.89" y="206.24" incLanes=":A2_1_0 A1A2_1" intLanes=":A2_3_0 :A2_4_0 :A2_5_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_7_0" type="internal" x="2.17" y="207.20" incLanes=":A2_2_0" intLanes=":A2_5_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_8_0" type="internal" x="-1.03" y="192.80" incLanes=":A2_3_0" intLanes=":A2_0_0 :A2_1_0 :A2_5_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_9_0" type="internal" x="7.20" y="197.83" incLanes=":A2_4_0" intLanes=":A2_1_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A3_6_0" type="internal" x="-0.89" y="306.24" incLanes=":A3_1_0 A2A3_1" intLanes=":A3_3_0 :A3_4_0 :A3_5_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_7_0" type="internal" x="2.17" y="307.20" incLanes=":A3_2_0" intLanes=":A3_5_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_8_0" type="internal" x="-1.03" y="292.80" incLanes=":A3_3_0" intLanes=":A3_0_0 :A3_1_0 :A3_5_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_9_0" type="internal" x="7.20" y="297.83" incLanes=":A3_4_0" intLanes=":A3_1_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":B0_6_0" type="internal" x="92.80" y="2.17" incLanes=":B0_0_0" intLanes=":B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B0_7_0" type="internal" x="107.20" y="-1.03" incLanes=":B0_1_0" intLanes=":B0_3_0 :B0_4_0 :B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_8_0" type="internal" x="102.17" y="7.20" incLanes=":B0_2_0" intLanes=":B0_5_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_9_0" type="internal" x="93.76" y="-0.89" incLanes=":B0_5_0 C0B0_1" intLanes=":B0_1_0 :B0_2_0 :B0_3_0 :B0_c0_0 :B0_c2_0"/>
    <junction id=":B1_12_0" type="internal" x="92.80" y="102.17" incLanes=":B1_0_0" intLanes=":B1_4_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_13_0" type="internal" x="99.11" y="106.24" incLanes=":B1_2_0 B0B1_1" intLanes=":B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_10_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_14_0" type="internal" x="102.17" y="107.20" incLanes=":B1_3_0" intLanes=":B1_7_0 :B1_11_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_15_0" type="internal" x="106.24" y="100.89" incLanes=":B1_5_0 A1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_16_0" type="internal" x="107.20" y="97.83" incLanes=":B1_6_0" intLanes=":B1_2_0 :B1_10_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_17_0" type="internal" x="100.89" y="93.76" incLanes=":B1_8_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_18_0" type="internal" x="97.83" y="92.80" incLanes=":B1_9_0" intLanes=":B1_1_0 :B1_5_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_19_0" type="internal" x="93.76" y="99.11" incLanes=":B1_11_0 C1B1_1" intLanes=":B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="92.80" y="202.17" incLanes=":B2_0_0" intLanes=":B2_4_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B2_13_0" type="internal" x="99.11" y="206.24" incLanes=":B2_2_0 B1B2_1" intLanes=":B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="102.17" y="207.20" incLanes=":B2_3_0" intLanes=":B2_7_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_15_0" type="internal" x="106.24" y="200.89" incLanes=":B2_5_0 A2B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_16_0" type="internal" x="107.20" y="197.83" incLanes=":B2_6_0" intLanes=":B2_2_0 :B2_10_0 :B2_c1_0 :B2_c2_0"/>
    <junction id=":B2_17_0" type="internal" x="100.89" y="193.76" incLanes=":B2_8_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_4_0 :B2_5_0 :B2_10_0 :B2_11_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_18_0" type="internal" x="97.83" y="192.80" incLanes=":B2_9_0" intLanes=":B2_1_0 :B2_5_0 :B2_c2_0 :B2_c3_0"/>
    <junction id=":B2_19_0" type="internal" x="93.76" y="199.11" incLanes=":B2_11_0 C2B2_1" intLanes=":B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0 :B2_c0_0 :B2_c3_0"/>
    <junction id=":B3_12_0" type="internal" x="92.80" y="302.17" incLanes=":B3_0_0" intLanes=":B3_4_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B3_13_0" type="internal" x="99.11" y="306.24" incLanes=":B3_2_0 B2B3_1" intLanes=":B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_10_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_14_0" type="internal" x="102.17" y="307.20" incLanes=":B3_3_0" intLanes=":B3_7_0 :B3_11_0 :B3_c0_0 :B3_c1_0"/>
    <junction id=":B3_15_0" type="internal" x="106.24" y="300.89" incLanes=":B3_5_0 A3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_16_0" type="internal" x="107.20" y="297.83" incLanes=":B3_6_0" intLanes=":B3_2_0 :B3_10_0 :B3_c1_0 :B3_c2_0"/>
    <junction id=":B3_17_0" type="internal" x="100.89" y="293.76" incLanes=":B3_8_0 B4B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_4_0 :B3_5_0 :B3_10_0 :B3_11_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_18_0" type="internal" x="97.83" y="292.80" incLanes=":B3_9_0" intLanes=":B3_1_0 :B3_5_0 :B3_c2_0 :B3_c3_0"/>
    <junction id=":B3_19_0" type="internal" x="93.76" y="299.11" incLanes=":B3_11_0 C3B3_1" intLanes=":B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0 :B3_c0_0 :B3_c3_0"/>
    <junction id=":B4_6_0" type="internal" x="106.24" y="400.89" incLanes=":B4_1_0 A4B4_1" intLanes=":B4_3_0 :B4_4_0 :B4_5_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_7_0" type="internal" x="107.20" y="397.83" incLanes=":B4_2_0" intLanes=":B4_5_0 :B4_c0_0 :B4_c1_0"/>
    <junction id=":B4_8_0" type="internal" x="92.80" y="401.03" incLanes=":B4_3_0" intLanes=":B4_0_0 :B4_1_0 :B4_5_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":B4_9_0" type="internal" x="97.83" y="392.80" incLanes=":B4_4_0" intLanes=":B4_1_0 :B4_c1_0 :B4_c2_0"/>
    <junction id=":C0_6_0" type="internal" x="192.80" y="2.17" incLanes=":C0_0_0" intLanes=":C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C0_7_0" type="internal" x="207.20" y="-1.03" incLanes=":C0_1_0" intLanes=":C0_3_0 :C0_4_0 :C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_8_0" type="internal" x="202.17" y="7.20" incLanes=":C0_2_0" intLanes=":C0_5_0 :C0_c0_0 :C0_c1_0"/>
    <junction id=":C0_9_0" type="internal" x="193.76" y="-0.89" incLanes=":C0_5_0 D0C0_1" intLanes=":C0_1_0 :C0_2_0 :C0_3_0 :C0_c0_0 :C0_c2_0"/>
    <junction id=":C1_12_0" type="internal" x="192.80" y="102.17" incLanes=":C1_0_0" intLanes=":C1_4_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C1_13_0" type="internal" x="199.11" y="106.24" incLanes=":C1_2_0 C0C1_1" intLanes=":C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_10_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_14_0" type="internal" x="202.17" y="107.20" incLanes=":C1_3_0" intLanes=":C1_7_0 :C1_11_0 :C1_c0_0 :C1_c1_0"/>
    <junction id=":C1_15_0" type="internal" x="206.24" y="100.89" incLanes=":C1_5_0 B1C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_16_0" type="internal" x="207.20" y="97.83" incLanes=":C1_6_0" intLanes=":C1_2_0 :C1_10_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_17_0" type="internal" x="200.89" y="93.76" incLanes=":C1_8_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_4_0 :C1_5_0 :C1_10_0 :C1_11_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_18_0" type="internal" x="197.83" y="92.80" incLanes=":C1_9_0" intLanes=":C1_1_0 :C1_5_0 :C1_c2_0 :C1_c3_0"/>
    <junction id=":C1_19_0" type="internal" x="193.76" y="99.11" incLanes=":C1_11_0 D1C1_1" intLanes=":C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_c0_0 :C1_c3_0"/>
    <junction id=":C2_12_0" type="internal" x="192.80" y="202.17" incLanes=":C2_0_0" intLanes=":C2_4_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C2_13_0" type="internal" x="199.11" y="206.24" incLanes=":C2_2_0 C1C2_1" intLanes=":C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_10_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_14_0" type="internal" x="202.17" y="207.20" incLanes=":C2_3_0" intLanes=":C2_7_0 :C2_11_0 :C2_c0_0 :C2_c1_0"/>
    <junction id=":C2_15_0" type="internal" x="206.24" y="200.89" incLanes=":C2_5_0 B2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_16_0" type="internal" x="207.20" y="197.83" incLanes=":C2_6_0" intLanes=":C2_2_0 :C2_10_0 :C2_c1_0 :C2_c2_0"/>
    <junction id=":C2_17_0" type="internal" x="200.89" y="193.76" incLanes=":C2_8_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_4_0 :C2_5_0 :C2_10_0 :C2_11_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_18_0" type="internal" x="197.83" y="192.80" incLanes=":C2_9_0" intLanes=":C2_1_0 :C2_5_0 :C2_c2_0 :C2_c3_0"/>
    <junction id=":C2_19_0" type="internal" x="193.76" y="199.11" incLanes=":C2_11_0 D2C2_1" intLanes=":C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_c0_0 :C2_c3_0"/>
    <junction id=":C3_12_0" type="internal" x="192.80" y="302.17" incLanes=":C3_0_0" intLanes=":C3_4_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C3_13_0" type="internal" x="199.11" y="306.24" incLanes=":C3_2_0 C2C3_1" intLanes=":C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_10_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_14_0" type="internal" x="202.17" y="307.20" incLanes=":C3_3_0" intLanes=":C3_7_0 :C3_11_0 :C3_c0_0 :C3_c1_0"/>
    <junction id=":C3_15_0" type="internal" x="206.24" y="300.89" incLanes=":C3_5_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_16_0" type="internal" x="207.20" y="297.83" incLanes=":C3_6_0" intLanes=":C3_2_0 :C3_10_0 :C3_c1_0 :C3_c2_0"/>
    <junction id=":C3_17_0" type="internal" x="200.89" y="293.76" incLanes=":C3_8_0 C4C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_18_0" type="internal" x="197.83" y="292.80" incLanes=":C3_9_0" intLanes=":C3_1_0 :C3_5_0 :C3_c2_0 :C3_c3_0"/>
    <junction id=":C3_19_0" type="internal" x="193.76" y="299.11" incLanes=":C3_11_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0 :C3_c0_0 :C3_c3_0"/>
    <junction id=":C4_6_0" type="internal" x="206.24" y="400.89" incLanes=":C4_1_0 B4C4_1" intLanes=":C4_3_0 :C4_4_0 :C4_5_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_7_0" type="internal" x="207.20" y="397.83" incLanes=":C4_2_0" intLanes=":C4_5_0 :C4_c0_0 :C4_c1_0"/>
    <junction id=":C4_8_0" type="internal" x="192.80" y="401.03" incLanes=":C4_3_0" intLanes=":C4_0_0 :C4_1_0 :C4_5_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":C4_9_0" type="internal" x="197.83" y="392.80" incLanes=":C4_4_0" intLanes=":C4_1_0 :C4_c1_0 :C4_c2_0"/>
    <junction id=":D0_6_0" type="internal" x="292.80" y="2.17" incLanes=":D0_0_0" intLanes=":D0_3_0 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D0_7_0" type="internal" x="307.20" y="-1.03" incLanes=":D0_1_0" intLanes=":D0_3_0 :D0_4_0 :D0_5_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_8_0" type="internal" x="302.17" y="7.20" incLanes=":D0_2_0" intLanes=":D0_5_0 :D0_c0_0 :D0_c1_0"/>
    <junction id=":D0_9_0" type="internal" x="293.76" y="-0.89" incLanes=":D0_5_0 E0D0_1" intLanes=":D0_1_0 :D0_2_0 :D0_3_0 :D0_c0_0 :D0_c2_0"/>
    <junction id=":D1_12_0" type="internal" x="292.80" y="102.17" incLanes=":D1_0_0" intLanes=":D1_4_0 :D1_8_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D1_13_0" type="internal" x="299.11" y="106.24" incLanes=":D1_2_0 D0D1_1" intLanes=":D1_4_0 :D1_5_0 :D1_6_0 :D1_7_0 :D1_10_0 :D1_11_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_14_0" type="internal" x="302.17" y="107.20" incLanes=":D1_3_0" intLanes=":D1_7_0 :D1_11_0 :D1_c0_0 :D1_c1_0"/>
    <junction id=":D1_15_0" type="internal" x="306.24" y="100.89" incLanes=":D1_5_0 C1D1_1" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_16_0" type="internal" x="307.20" y="97.83" incLanes=":D1_6_0" intLanes=":D1_2_0 :D1_10_0 :D1_c1_0 :D1_c2_0"/>
    <junction id=":D1_17_0" type="internal" x="300.89" y="93.76" incLanes=":D1_8_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_4_0 :D1_5_0 :D1_10_0 :D1_11_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_18_0" type="internal" x="297.83" y="92.80" incLanes=":D1_9_0" intLanes=":D1_1_0 :D1_5_0 :D1_c2_0 :D1_c3_0"/>
    <junction id=":D1_19_0" type="internal" x="293.76" y="99.11" incLanes=":D1_11_0 E1D1_1" intLanes=":D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0 :D1_c0_0 :D1_c3_0"/>
    <junction id=":D2_12_0" type="internal" x="292.80" y="202.17" incLanes=":D2_0_0" intLanes=":D2_4_0 :D2_8_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D2_13_0" type="internal" x="299.11" y="206.24" incLanes=":D2_2_0 D1D2_1" intLanes=":D2_4_0 :D2_5_0 :D2_6_0 :D2_7_0 :D2_10_0 :D2_11_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_14_0" type="internal" x="302.17" y="207.20" incLanes=":D2_3_0" intLanes=":D2_7_0 :D2_11_0 :D2_c0_0 :D2_c1_0"/>
    <junction id=":D2_15_0" type="internal" x="306.24" y="200.89" incLanes=":D2_5_0 C2D2_1" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_16_0" type="internal" x="307.20" y="197.83" incLanes=":D2_6_0" intLanes=":D2_2_0 :D2_10_0 :D2_c1_0 :D2_c2_0"/>
    <junction id=":D2_17_0" type="internal" x="300.89" y="193.76" incLanes=":D2_8_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_4_0 :D2_5_0 :D2_10_0 :D2_11_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_18_0" type="internal" x="297.83" y="192.80" incLanes=":D2_9_0" intLanes=":D2_1_0 :D2_5_0 :D2_c2_0 :D2_c3_0"/>
    <junction id=":D2_19_0" type="internal" x="293.76" y="199.11" incLanes=":D2_11_0 E2D2_1" intLanes=":D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0 :D2_c0_0 :D2_c3_0"/>
    <junction id=":D3_12_0" type="internal" x="292.80" y="302.17" incLanes=":D3_0_0" intLanes=":D3_4_0 :D3_8_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D3_13_0" type="internal" x="299.11" y="306.24" incLanes=":D3_2_0 D2D3_1" intLanes=":D3_4_0 :D3_5_0 :D3_6_0 :D3_7_0 :D3_10_0 :D3_11_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_14_0" type="internal" x="302.17" y="307.20" incLanes=":D3_3_0" intLanes=":D3_7_0 :D3_11_0 :D3_c0_0 :D3_c1_0"/>
    <junction id=":D3_15_0" type="internal" x="306.24" y="300.89" incLanes=":D3_5_0 C3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_16_0" type="internal" x="307.20" y="297.83" incLanes=":D3_6_0" intLanes=":D3_2_0 :D3_10_0 :D3_c1_0 :D3_c2_0"/>
    <junction id=":D3_17_0" type="internal" x="300.89" y="293.76" incLanes=":D3_8_0 D4D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_18_0" type="internal" x="297.83" y="292.80" incLanes=":D3_9_0" intLanes=":D3_1_0 :D3_5_0 :D3_c2_0 :D3_c3_0"/>
    <junction id=":D3_19_0" type="internal" x="293.76" y="299.11" incLanes=":D3_11_0 E3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0 :D3_c0_0 :D3_c3_0"/>
    <junction id=":D4_6_0" type="internal" x="306.24" y="400.89" incLanes=":D4_1_0 C4D4_1" intLanes=":D4_3_0 :D4_4_0 :D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_7_0" type="internal" x="307.20" y="397.83" incLanes=":D4_2_0" intLanes=":D4_5_0 :D4_c0_0 :D4_c1_0"/>
    <junction id=":D4_8_0" type="internal" x="292.80" y="401.03" incLanes=":D4_3_0" intLanes=":D4_0_0 :D4_1_0 :D4_5_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":D4_9_0" type="internal" x="297.83" y="392.80" incLanes=":D4_4_0" intLanes=":D4_1_0 :D4_c1_0 :D4_c2_0"/>
    <junction id=":E0_2_0" type="internal" x="400.56" y="1.20" incLanes=":E0_1_0" intLanes=":E0_c0_0"/>
    <junction id=":E1_6_0" type="internal" x="392.80" y="102.17" incLanes=":E1_0_0" intLanes=":E1_3_0 :E1_c0_0 :E1_c2_0"/>
    <junction id=":E1_7_0" type="internal" x="400.89" y="93.76" incLanes=":E1_3_0 E2E1_1" intLanes=":E1_0_0 :E1_1_0 :E1_5_0 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_8_0" type="internal" x="397.83" y="92.80" incLanes=":E1_4_0" intLanes=":E1_1_0 :E1_c1_0 :E1_c2_0"/>
    <junction id=":E1_9_0" type="internal" x="401.03" y="107.20" incLanes=":E1_5_0" intLanes=":E1_1_0 :E1_2_0 :E1_3_0 :E1_c0_0 :E1_c2_0"/>
    <junction id=":E2_6_0" type="internal" x="392.80" y="202.17" incLanes=":E2_0_0" intLanes=":E2_3_0 :E2_c0_0 :E2_c2_0"/>
    <junction id=":E2_7_0" type="internal" x="400.89" y="193.76" incLanes=":E2_3_0 E3E2_1" intLanes=":E2_0_0 :E2_1_0 :E2_5_0 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_8_0" type="internal" x="397.83" y="192.80" incLanes=":E2_4_0" intLanes=":E2_1_0 :E2_c1_0 :E2_c2_0"/>
    <junction id=":E2_9_0" type="internal" x="401.03" y="207.20" incLanes=":E2_5_0" intLanes=":E2_1_0 :E2_2_0 :E2_3_0 :E2_c0_0 :E2_c2_0"/>
    <junction id=":E3_6_0" type="internal" x="392.80" y="302.17" incLanes=":E3_0_0" intLanes=":E3_3_0 :E3_c0_0 :E3_c2_0"/>
    <junction id=":E3_7_0" type="internal" x="400.89" y="293.76" incLanes=":E3_3_0 E4E3_1" intLanes=":E3_0_0 :E3_1_0 :E3_5_0 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_8_0" type="internal" x="397.83" y="292.80" incLanes=":E3_4_0" intLanes=":E3_1_0 :E3_c1_0 :E3_c2_0"/>
    <junction id=":E3_9_0" type="internal" x="401.03" y="307.20" incLanes=":E3_5_0" intLanes=":E3_1_0 :E3_2_0 :E3_3_0 :E3_c0_0 :E3_c2_0"/>

    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" tl="B0" linkIndex="4" dir="s" state="o"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_5_0" tl="B0" linkIndex="5" dir="l" state="o"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_0" tl="A0" linkIndex="0" dir="l" state="o"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_4_0" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_9_0" tl="B1" linkIndex="9" dir="r" state="o"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_10_0" tl="B1" linkIndex="10" dir="s" state="o"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_0" tl="A1" linkIndex="0" dir="s" state="o"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_1_0" tl="A1" linkIndex="1" dir="l" state="o"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_4_0" tl="A3" linkIndex="4" dir="r" state="o"/>
    <connection from="A2A3" to="A3A4" fromLane="1" toLane="1" via=":A3_5_0" tl="A3" linkIndex="5" dir="s" state="o"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_9_0" tl="B2" linkIndex="9" dir="r" state="o"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_10_0" tl="B2" linkIndex="10" dir="s" state="o"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_11_0" tl="B2" linkIndex="11" dir="l" state="o"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="s" state="o"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="l" state="o"/>
    <connection from="A3A4" to="A4B4" fromLane="1" toLane="1" via=":A4_1_0" tl="A4" linkIndex="1" dir="r" state="o"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_9_0" tl="B3" linkIndex="9" dir="r" state="o"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_10_0" tl="B3" linkIndex="10" dir="s" state="o"/>
    <connection from="A3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_11_0" tl="B3" linkIndex="11" dir="l" state="o"/>
    <connection from="A4A3" to="A3A2" fromLane="1" toLane="1" via=":A3_0_0" tl="A3" linkIndex="0" dir="s" state="o"/>
    <connection from="A4A3" to="A3B3" fromLane="1" toLane="1" via=":A3_1_0" tl="A3" linkIndex="1" dir="l" state="o"/>
    <connection from="A4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_4_0" tl="B4" linkIndex="4" dir="r" state="o"/>
    <connection from="A4B4" to="B4C4" fromLane="1" toLane="1" via=":B4_5_0" tl="B4" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_1_0" tl="A0" linkIndex="1" dir="r" state="o"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_6_0" tl="B1" linkIndex="6" dir="r" state="o"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="s" state="o"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_8_0" tl="B1" linkIndex="8" dir="l" state="o"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_4_0" tl="C0" linkIndex="4" dir="s" state="o"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_5_0" tl="C0" linkIndex="5" dir="l" state="o"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_2_0" tl="A1" linkIndex="2" dir="r" state="o"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="o"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" tl="B0" linkIndex="1" dir="l" state="o"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_0" tl="B2" linkIndex="6" dir="r" state="o"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_7_0" tl="B2" linkIndex="7" dir="s" state="o"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_8_0" tl="B2" linkIndex="8" dir="l" state="o"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_9_0" tl="C1" linkIndex="9" dir="r" state="o"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_10_0" tl="C1" linkIndex="10" dir="s" state="o"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="r" state="o"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_3_0" tl="A2" linkIndex="3" dir="l" state="o"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="o"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="o"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" tl="B1" linkIndex="2" dir="l" state="o"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_6_0" tl="B3" linkIndex="6" dir="r" state="o"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_7_0" tl="B3" linkIndex="7" dir="s" state="o"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_8_0" tl="B3" linkIndex="8" dir="l" state="o"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_9_0" tl="C2" linkIndex="9" dir="r" state="o"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_10_0" tl="C2" linkIndex="10" dir="s" state="o"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_11_0" tl="C2" linkIndex="11" dir="l" state="o"/>
    <connection from="B3A3" to="A3A4" fromLane="1" toLane="1" via=":A3_2_0" tl="A3" linkIndex="2" dir="r" state="o"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_3_0" tl="A3" linkIndex="3" dir="l" state="o"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" tl="B2" linkIndex="0" dir="r" state="o"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_1_0" tl="B2" linkIndex="1" dir="s" state="o"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_2_0" tl="B2" linkIndex="2" dir="l" state="o"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_2_0" tl="B4" linkIndex="2" dir="r" state="o"/>
    <connection from="B3B4" to="B4A4" fromLane="1" toLane="1" via=":B4_3_0" tl="B4" linkIndex="3" dir="l" state="o"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_9_0" tl="C3" linkIndex="9" dir="r" state="o"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_10_0" tl="C3" linkIndex="10" dir="s" state="o"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_11_0" tl="C3" linkIndex="11" dir="l" state="o"/>
    <connection from="B4A4" to="A4A3" fromLane="1" toLane="1" via=":A4_0_0" tl="A4" linkIndex="0" dir="l" state="o"/>
    <connection from="B4B3" to="B3A3" fromLane="1" toLane="1" via=":B3_0_0" tl="B3" linkIndex="0" dir="r" state="o"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_1_0" tl="B3" linkIndex="1" dir="s" state="o"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_2_0" tl="B3" linkIndex="2" dir="l" state="o"/>
    <connection from="B4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_4_0" tl="C4" linkIndex="4" dir="r" state="o"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_5_0" tl="C4" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_2_0" tl="B0" linkIndex="2" dir="r" state="o"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="s" state="o"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_6_0" tl="C1" linkIndex="6" dir="r" state="o"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="s" state="o"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_8_0" tl="C1" linkIndex="8" dir="l" state="o"/>
    <connection from="C0D0" to="D0E0" fromLane="1" toLane="1" via=":D0_4_0" tl="D0" linkIndex="4" dir="s" state="o"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_5_0" tl="D0" linkIndex="5" dir="l" state="o"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="r" state="o"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_4_0" tl="B1" linkIndex="4" dir="s" state="o"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_5_0" tl="B1" linkIndex="5" dir="l" state="o"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="o"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_1_0" tl="C0" linkIndex="1" dir="l" state="o"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_6_0" tl="C2" linkIndex="6" dir="r" state="o"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_7_0" tl="C2" linkIndex="7" dir="s" state="o"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_8_0" tl="C2" linkIndex="8" dir="l" state="o"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_9_0" tl="D1" linkIndex="9" dir="r" state="o"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_10_0" tl="D1" linkIndex="10" dir="s" state="o"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_3_0" tl="B2" linkIndex="3" dir="r" state="o"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" tl="B2" linkIndex="4" dir="s" state="o"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_5_0" tl="B2" linkIndex="5" dir="l" state="o"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="o"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="o"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_2_0" tl="C1" linkIndex="2" dir="l" state="o"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_6_0" tl="C3" linkIndex="6" dir="r" state="o"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_7_0" tl="C3" linkIndex="7" dir="s" state="o"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_8_0" tl="C3" linkIndex="8" dir="l" state="o"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_9_0" tl="D2" linkIndex="9" dir="r" state="o"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_10_0" tl="D2" linkIndex="10" dir="s" state="o"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_11_0" tl="D2" linkIndex="11" dir="l" state="o"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_3_0" tl="B3" linkIndex="3" dir="r" state="o"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_4_0" tl="B3" linkIndex="4" dir="s" state="o"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_5_0" tl="B3" linkIndex="5" dir="l" state="o"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" tl="C2" linkIndex="0" dir="r" state="o"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_1_0" tl="C2" linkIndex="1" dir="s" state="o"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_2_0" tl="C2" linkIndex="2" dir="l" state="o"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_2_0" tl="C4" linkIndex="2" dir="r" state="o"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_3_0" tl="C4" linkIndex="3" dir="l" state="o"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_9_0" tl="D3" linkIndex="9" dir="r" state="o"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_10_0" tl="D3" linkIndex="10" dir="s" state="o"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_11_0" tl="D3" linkIndex="11" dir="l" state="o"/>
    <connection from="C4B4" to="B4A4" fromLane="1" toLane="1" via=":B4_0_0" tl="B4" linkIndex="0" dir="s" state="o"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_1_0" tl="B4" linkIndex="1" dir="l" state="o"/>
    <connection from="C4C3" to="C3B3" fromLane="1" toLane="1" via=":C3_0_0" tl="C3" linkIndex="0" dir="r" state="o"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_1_0" tl="C3" linkIndex="1" dir="s" state="o"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_2_0" tl="C3" linkIndex="2" dir="l" state="o"/>
    <connection from="C4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_4_0" tl="D4" linkIndex="4" dir="r" state="o"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_5_0" tl="D4" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" tl="C0" linkIndex="2" dir="r" state="o"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="s" state="o"/>
    <connection from="D0D1" to="D1E1" fromLane="1" toLane="1" via=":D1_6_0" tl="D1" linkIndex="6" dir="r" state="o"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="s" state="o"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_8_0" tl="D1" linkIndex="8" dir="l" state="o"/>
    <connection from="D0E0" to="E0E1" fromLane="1" toLane="1" via=":E0_1_0" tl="E0" linkIndex="1" dir="l" state="o"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="r" state="o"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_4_0" tl="C1" linkIndex="4" dir="s" state="o"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_5_0" tl="C1" linkIndex="5" dir="l" state="o"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="o"/>
    <connection from="D1D0" to="D0E0" fromLane="1" toLane="1" via=":D0_1_0" tl="D0" linkIndex="1" dir="l" state="o"/>
    <connection from="D1D2" to="D2E2" fromLane="1" toLane="1" via=":D2_6_0" tl="D2" linkIndex="6" dir="r" state="o"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_7_0" tl="D2" linkIndex="7" dir="s" state="o"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_8_0" tl="D2" linkIndex="8" dir="l" state="o"/>
    <connection from="D1E1" to="E1E0" fromLane="1" toLane="1" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_5_0" tl="E1" linkIndex="5" dir="l" state="o"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_3_0" tl="C2" linkIndex="3" dir="r" state="o"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_4_0" tl="C2" linkIndex="4" dir="s" state="o"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_5_0" tl="C2" linkIndex="5" dir="l" state="o"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="o"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="o"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_2_0" tl="D1" linkIndex="2" dir="l" state="o"/>
    <connection from="D2D3" to="D3E3" fromLane="1" toLane="1" via=":D3_6_0" tl="D3" linkIndex="6" dir="r" state="o"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_7_0" tl="D3" linkIndex="7" dir="s" state="o"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_8_0" tl="D3" linkIndex="8" dir="l" state="o"/>
    <connection from="D2E2" to="E2E1" fromLane="1" toLane="1" via=":E2_4_0" tl="E2" linkIndex="4" dir="r" state="o"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_5_0" tl="E2" linkIndex="5" dir="l" state="o"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_3_0" tl="C3" linkIndex="3" dir="r" state="o"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_4_0" tl="C3" linkIndex="4" dir="s" state="o"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_5_0" tl="C3" linkIndex="5" dir="l" state="o"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_0_0" tl="D2" linkIndex="0" dir="r" state="o"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_1_0" tl="D2" linkIndex="1" dir="s" state="o"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_2_0" tl="D2" linkIndex="2" dir="l" state="o"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_2_0" tl="D4" linkIndex="2" dir="r" state="o"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_3_0" tl="D4" linkIndex="3" dir="l" state="o"/>
    <connection from="D3E3" to="E3E2" fromLane="1" toLane="1" via=":E3_4_0" tl="E3" linkIndex="4" dir="r" state="o"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_5_0" tl="E3" linkIndex="5" dir="l" state="o"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_0_0" tl="C4" linkIndex="0" dir="s" state="o"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_1_0" tl="C4" linkIndex="1" dir="l" state="o"/>
    <connection from="D4D3" to="D3C3" fromLane="1" toLane="1" via=":D3_0_0" tl="D3" linkIndex="0" dir="r" state="o"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_1_0" tl="D3" linkIndex="1" dir="s" state="o"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_2_0" tl="D3" linkIndex="2" dir="l" state="o"/>
    <connection from="D4E4" to="E4E3" fromLane="1" toLane="1" via=":E4_1_0" tl="E4" linkIndex="1" dir="r" state="o"/>
    <connection from="E0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_2_0" tl="D0" linkIndex="2" dir="r" state="o"/>
    <connection from="E0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="s" state="o"/>
    <connection from="E0E1" to="E1E2" fromLane="1" toLane="1" via=":E1_2_0" tl="E1" linkIndex="2" dir="s" state="o"/>
    <connection from="E0E1" to="E1D1" fromLane="1" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>
    <connection from="E1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="r" state="o"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" tl="D1" linkIndex="4" dir="s" state="o"/>
    <connection from="E1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_5_0" tl="D1" linkIndex="5" dir="l" state="o"/>
    <connection from="E1E0" to="E0D0" fromLane="1" toLane="1" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="o"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_2_0" tl="E2" linkIndex="2" dir="s" state="o"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_3_0" tl="E2" linkIndex="3" dir="l" state="o"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" tl="D2" linkIndex="3" dir="r" state="o"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_4_0" tl="D2" linkIndex="4" dir="s" state="o"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_5_0" tl="D2" linkIndex="5" dir="l" state="o"/>
    <connection from="E2E1" to="E1D1" fromLane="1" toLane="1" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="o"/>
    <connection from="E2E1" to="E1E0" fromLane="1" toLane="1" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="o"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_2_0" tl="E3" linkIndex="2" dir="s" state="o"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_3_0" tl="E3" linkIndex="3" dir="l" state="o"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_3_0" tl="D3" linkIndex="3" dir="r" state="o"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_4_0" tl="D3" linkIndex="4" dir="s" state="o"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_5_0" tl="D3" linkIndex="5" dir="l" state="o"/>
    <connection from="E3E2" to="E2D2" fromLane="1" toLane="1" via=":E2_0_0" tl="E2" linkIndex="0" dir="r" state="o"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_1_0" tl="E2" linkIndex="1" dir="s" state="o"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_0_0" tl="E4" linkIndex="0" dir="l" state="o"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_0_0" tl="D4" linkIndex="0" dir="s" state="o"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_1_0" tl="D4" linkIndex="1" dir="l" state="o"/>
    <connection from="E4E3" to="E3D3" fromLane="1" toLane="1" via=":E3_0_0" tl="E3" linkIndex="0" dir="r" state="o"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_1_0" tl="E3" linkIndex="1" dir="s" state="o"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_1" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="1" via=":A1_6_0" dir="l" state="m"/>
    <connection from=":A1_6" to="A1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="1" via=":A1_7_0" dir="r" state="m"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_3" to="A1A0" fromLane="0" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from=":A1_8" to="A1A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_4" to="A1B1" fromLane="0" toLane="1" via=":A1_9_0" dir="r" state="m"/>
    <connection from=":A1_9" to="A1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_1" to="A2B2" fromLane="0" toLane="1" via=":A2_6_0" dir="l" state="m"/>
    <connection from=":A2_6" to="A2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_2" to="A2A3" fromLane="0" toLane="1" via=":A2_7_0" dir="r" state="m"/>
    <connection from=":A2_7" to="A2A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_3" to="A2A1" fromLane="0" toLane="1" via=":A2_8_0" dir="l" state="m"/>
    <connection from=":A2_8" to="A2A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_4" to="A2B2" fromLane="0" toLane="1" via=":A2_9_0" dir="r" state="m"/>
    <connection from=":A2_9" to="A2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_5" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_0" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_1" to="A3B3" fromLane="0" toLane="1" via=":A3_6_0" dir="l" state="m"/>
    <connection from=":A3_6" to="A3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_2" to="A3A4" fromLane="0" toLane="1" via=":A3_7_0" dir="r" state="m"/>
    <connection from=":A3_7" to="A3A4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_3" to="A3A2" fromLane="0" toLane="1" via=":A3_8_0" dir="l" state="m"/>
    <connection from=":A3_8" to="A3A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_4" to="A3B3" fromLane="0" toLane="1" via=":A3_9_0" dir="r" state="m"/>
    <connection from=":A3_9" to="A3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_5" to="A3A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A4_0" to="A4A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A4_1" to="A4B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" via=":B0_6_0" dir="r" state="m"/>
    <connection from=":B0_6" to="B0A0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from=":B0_7" to="B0C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="r" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0B1" fromLane="0" toLane="1" via=":B0_9_0" dir="l" state="m"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" via=":B1_12_0" dir="r" state="m"/>
    <connection from=":B1_12" to="B1A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_3" to="B1B2" fromLane="0" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from=":B1_14" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_4" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1B0" fromLane="0" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from=":B1_15" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="r" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="1" via=":B1_18_0" dir="r" state="m"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_10" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" via=":B2_12_0" dir="r" state="m"/>
    <connection from=":B2_12" to="B2A2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_3" to="B2B3" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="1" via=":B2_15_0" dir="l" state="m"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" via=":B2_16_0" dir="r" state="m"/>
    <connection from=":B2_16" to="B2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_8" to="B2A2" fromLane="0" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="1" via=":B2_18_0" dir="r" state="m"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B3" fromLane="0" toLane="1" via=":B2_19_0" dir="l" state="m"/>
    <connection from=":B2_19" to="B2B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="1" via=":B3_12_0" dir="r" state="m"/>
    <connection from=":B3_12" to="B3A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="1" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="1" via=":B3_14_0" dir="r" state="m"/>
    <connection from=":B3_14" to="B3B4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_4" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B2" fromLane="0" toLane="1" via=":B3_15_0" dir="l" state="m"/>
    <connection from=":B3_15" to="B3B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_6" to="B3C3" fromLane="0" toLane="1" via=":B3_16_0" dir="r" state="m"/>
    <connection from=":B3_16" to="B3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_7" to="B3B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_8" to="B3A3" fromLane="0" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="1" via=":B3_18_0" dir="r" state="m"/>
    <connection from=":B3_18" to="B3B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B3_10" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B4" fromLane="0" toLane="1" via=":B3_19_0" dir="l" state="m"/>
    <connection from=":B3_19" to="B3B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_0" to="B4A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B4_1" to="B4B3" fromLane="0" toLane="1" via=":B4_6_0" dir="l" state="m"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="1" via=":B4_7_0" dir="r" state="m"/>
    <connection from=":B4_7" to="B4C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_3" to="B4A4" fromLane="0" toLane="1" via=":B4_8_0" dir="l" state="m"/>
    <connection from=":B4_8" to="B4A4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="1" via=":B4_9_0" dir="r" state="m"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B4_5" to="B4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" via=":C0_6_0" dir="r" state="m"/>
    <connection from=":C0_6" to="C0B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_1" to="C0D0" fromLane="0" toLane="1" via=":C0_7_0" dir="l" state="m"/>
    <connection from=":C0_7" to="C0D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" via=":C0_8_0" dir="r" state="m"/>
    <connection from=":C0_8" to="C0C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_4" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0C1" fromLane="0" toLane="1" via=":C0_9_0" dir="l" state="m"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" via=":C1_12_0" dir="r" state="m"/>
    <connection from=":C1_12" to="C1B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="1" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" via=":C1_14_0" dir="r" state="m"/>
    <connection from=":C1_14" to="C1C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C0" fromLane="0" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from=":C1_15" to="C1C0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="r" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="1" via=":C1_18_0" dir="r" state="m"/>
    <connection from=":C1_18" to="C1C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C1_10" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" via=":C2_12_0" dir="r" state="m"/>
    <connection from=":C2_12" to="C2B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="1" via=":C2_13_0" dir="l" state="m"/>
    <connection from=":C2_13" to="C2D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="1" via=":C2_14_0" dir="r" state="m"/>
    <connection from=":C2_14" to="C2C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from=":C2_15" to="C2C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="1" via=":C2_16_0" dir="r" state="m"/>
    <connection from=":C2_16" to="C2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C2_9" to="C2C1" fromLane="0" toLane="1" via=":C2_18_0" dir="r" state="m"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C2_10" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C3" fromLane="0" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from=":C2_19" to="C2C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="1" via=":C3_12_0" dir="r" state="m"/>
    <connection from=":C3_12" to="C3B3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="1" via=":C3_13_0" dir="l" state="m"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_3" to="C3C4" fromLane="0" toLane="1" via=":C3_14_0" dir="r" state="m"/>
    <connection from=":C3_14" to="C3C4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_4" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C2" fromLane="0" toLane="1" via=":C3_15_0" dir="l" state="m"/>
    <connection from=":C3_15" to="C3C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="1" via=":C3_16_0" dir="r" state="m"/>
    <connection from=":C3_16" to="C3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_8" to="C3B3" fromLane="0" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C3_9" to="C3C2" fromLane="0" toLane="1" via=":C3_18_0" dir="r" state="m"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C3_10" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C4" fromLane="0" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from=":C3_19" to="C3C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_0" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_1" to="C4C3" fromLane="0" toLane="1" via=":C4_6_0" dir="l" state="m"/>
    <connection from=":C4_6" to="C4C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_2" to="C4D4" fromLane="0" toLane="1" via=":C4_7_0" dir="r" state="m"/>
    <connection from=":C4_7" to="C4D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_3" to="C4B4" fromLane="0" toLane="1" via=":C4_8_0" dir="l" state="m"/>
    <connection from=":C4_8" to="C4B4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C4_4" to="C4C3" fromLane="0" toLane="1" via=":C4_9_0" dir="r" state="m"/>
    <connection from=":C4_9" to="C4C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C4_5" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="1" via=":D0_6_0" dir="r" state="m"/>
    <connection from=":D0_6" to="D0C0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_1" to="D0E0" fromLane="0" toLane="1" via=":D0_7_0" dir="l" state="m"/>
    <connection from=":D0_7" to="D0E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D0_2" to="D0D1" fromLane="0" toLane="1" via=":D0_8_0" dir="r" state="m"/>
    <connection from=":D0_8" to="D0D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_4" to="D0E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0D1" fromLane="0" toLane="1" via=":D0_9_0" dir="l" state="m"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="1" via=":D1_12_0" dir="r" state="m"/>
    <connection from=":D1_12" to="D1C1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_2" to="D1E1" fromLane="0" toLane="1" via=":D1_13_0" dir="l" state="m"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_14_0" dir="r" state="m"/>
    <connection from=":D1_14" to="D1D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D0" fromLane="0" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from=":D1_15" to="D1D0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="r" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D1_9" to="D1D0" fromLane="0" toLane="1" via=":D1_18_0" dir="r" state="m"/>
    <connection from=":D1_18" to="D1D0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D1_10" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D2" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="1" via=":D2_12_0" dir="r" state="m"/>
    <connection from=":D2_12" to="D2C2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_2" to="D2E2" fromLane="0" toLane="1" via=":D2_13_0" dir="l" state="m"/>
    <connection from=":D2_13" to="D2E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" via=":D2_14_0" dir="r" state="m"/>
    <connection from=":D2_14" to="D2D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from=":D2_15" to="D2D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="1" via=":D2_16_0" dir="r" state="m"/>
    <connection from=":D2_16" to="D2E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D2_9" to="D2D1" fromLane="0" toLane="1" via=":D2_18_0" dir="r" state="m"/>
    <connection from=":D2_18" to="D2D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D2_10" to="D2E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D3" fromLane="0" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from=":D2_19" to="D2D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="1" via=":D3_12_0" dir="r" state="m"/>
    <connection from=":D3_12" to="D3C3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_2" to="D3E3" fromLane="0" toLane="1" via=":D3_13_0" dir="l" state="m"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="1" via=":D3_14_0" dir="r" state="m"/>
    <connection from=":D3_14" to="D3D4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="1" via=":D3_15_0" dir="l" state="m"/>
    <connection from=":D3_15" to="D3D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_6" to="D3E3" fromLane="0" toLane="1" via=":D3_16_0" dir="r" state="m"/>
    <connection from=":D3_16" to="D3E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_8" to="D3C3" fromLane="0" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from=":D3_17" to="D3C3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D3_9" to="D3D2" fromLane="0" toLane="1" via=":D3_18_0" dir="r" state="m"/>
    <connection from=":D3_18" to="D3D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D3_10" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D4" fromLane="0" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from=":D3_19" to="D3D4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_0" to="D4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_1" to="D4D3" fromLane="0" toLane="1" via=":D4_6_0" dir="l" state="m"/>
    <connection from=":D4_6" to="D4D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_2" to="D4E4" fromLane="0" toLane="1" via=":D4_7_0" dir="r" state="m"/>
    <connection from=":D4_7" to="D4E4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_3" to="D4C4" fromLane="0" toLane="1" via=":D4_8_0" dir="l" state="m"/>
    <connection from=":D4_8" to="D4C4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":D4_4" to="D4D3" fromLane="0" toLane="1" via=":D4_9_0" dir="r" state="m"/>
    <connection from=":D4_9" to="D4D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":D4_5" to="D4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":E0_1" to="E0E1" fromLane="0" toLane="1" via=":E0_2_0" dir="l" state="m"/>
    <connection from=":E0_2" to="E0E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="1" via=":E1_6_0" dir="r" state="m"/>
    <connection from=":E1_6" to="E1D1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_2" to="E1E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1D1" fromLane="0" toLane="1" via=":E1_7_0" dir="l" state="m"/>
    <connection from=":E1_7" to="E1D1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E1_4" to="E1E0" fromLane="0" toLane="1" via=":E1_8_0" dir="r" state="m"/>
    <connection from=":E1_8" to="E1E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E1_5" to="E1E2" fromLane="0" toLane="1" via=":E1_9_0" dir="l" state="m"/>
    <connection from=":E1_9" to="E1E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E2_0" to="E2D2" fromLane="0" toLane="1" via=":E2_6_0" dir="r" state="m"/>
    <connection from=":E2_6" to="E2D2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_1" to="E2E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_2" to="E2E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E2_3" to="E2D2" fromLane="0" toLane="1" via=":E2_7_0" dir="l" state="m"/>
    <connection from=":E2_7" to="E2D2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E2_4" to="E2E1" fromLane="0" toLane="1" via=":E2_8_0" dir="r" state="m"/>
    <connection from=":E2_8" to="E2E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E2_5" to="E2E3" fromLane="0" toLane="1" via=":E2_9_0" dir="l" state="m"/>
    <connection from=":E2_9" to="E2E3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E3_0" to="E3D3" fromLane="0" toLane="1" via=":E3_6_0" dir="r" state="m"/>
    <connection from=":E3_6" to="E3D3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_1" to="E3E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_2" to="E3E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":E3_3" to="E3D3" fromLane="0" toLane="1" via=":E3_7_0" dir="l" state="m"/>
    <connection from=":E3_7" to="E3D3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E3_4" to="E3E2" fromLane="0" toLane="1" via=":E3_8_0" dir="r" state="m"/>
    <connection from=":E3_8" to="E3E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":E3_5" to="E3E4" fromLane="0" toLane="1" via=":E3_9_0" dir="l" state="m"/>
    <connection from=":E3_9" to="E3E4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":E4_0" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_1" to="E4E3" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" tl="A0" linkIndex="2" dir="s" state="M"/>
    <connection from=":A0_w1" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" tl="A1" linkIndex="8" dir="s" state="M"/>
    <connection from=":A1_w0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" tl="A1" linkIndex="6" dir="s" state="M"/>
    <connection from=":A1_w1" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" tl="A1" linkIndex="7" dir="s" state="M"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="8" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="6" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="7" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c2" fromLane="0" toLane="0" tl="A3" linkIndex="8" dir="s" state="M"/>
    <connection from=":A3_w0" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" tl="A3" linkIndex="6" dir="s" state="M"/>
    <connection from=":A3_w1" to="A3A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" tl="A3" linkIndex="7" dir="s" state="M"/>
    <connection from=":A3_w2" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_c0" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w0" to="A4A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4A4" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w1" to=":A4_c0" fromLane="0" toLane="0" tl="A4" linkIndex="2" dir="s" state="M"/>
    <connection from=":A4_w1" to="A4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3A4" to=":A4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" tl="B0" linkIndex="8" dir="s" state="M"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" tl="B0" linkIndex="6" dir="s" state="M"/>
    <connection from=":B0_w1" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" tl="B0" linkIndex="7" dir="s" state="M"/>
    <connection from=":B0_w2" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" tl="B1" linkIndex="15" dir="s" state="M"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" tl="B1" linkIndex="12" dir="s" state="M"/>
    <connection from=":B1_w1" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" tl="B1" linkIndex="13" dir="s" state="M"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" tl="B1" linkIndex="14" dir="s" state="M"/>
    <connection from=":B1_w3" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c3" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c3" fromLane="0" toLane="0" tl="B2" linkIndex="15" dir="s" state="M"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" tl="B2" linkIndex="12" dir="s" state="M"/>
    <connection from=":B2_w1" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" tl="B2" linkIndex="13" dir="s" state="M"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w3" to=":B2_c2" fromLane="0" toLane="0" tl="B2" linkIndex="14" dir="s" state="M"/>
    <connection from=":B2_w3" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c0" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c1" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c2" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_c3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w0" to=":B3_c3" fromLane="0" toLane="0" tl="B3" linkIndex="15" dir="s" state="M"/>
    <connection from=":B3_w0" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4B3" to=":B3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w1" to=":B3_c0" fromLane="0" toLane="0" tl="B3" linkIndex="12" dir="s" state="M"/>
    <connection from=":B3_w1" to="B3B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3B3" to=":B3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w2" to=":B3_c1" fromLane="0" toLane="0" tl="B3" linkIndex="13" dir="s" state="M"/>
    <connection from=":B3_w2" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B3" to=":B3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_w3" to=":B3_c2" fromLane="0" toLane="0" tl="B3" linkIndex="14" dir="s" state="M"/>
    <connection from=":B3_w3" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3B3" to=":B3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c0" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c1" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_c2" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w0" to=":B4_c2" fromLane="0" toLane="0" tl="B4" linkIndex="8" dir="s" state="M"/>
    <connection from=":B4_w0" to="B4A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4B4" to=":B4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w1" to=":B4_c0" fromLane="0" toLane="0" tl="B4" linkIndex="6" dir="s" state="M"/>
    <connection from=":B4_w1" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3B4" to=":B4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_w2" to=":B4_c1" fromLane="0" toLane="0" tl="B4" linkIndex="7" dir="s" state="M"/>
    <connection from=":B4_w2" to="B4B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4B4" to=":B4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c1" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c2" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to=":C0_c2" fromLane="0" toLane="0" tl="C0" linkIndex="8" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" tl="C0" linkIndex="6" dir="s" state="M"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w2" to=":C0_c1" fromLane="0" toLane="0" tl="C0" linkIndex="7" dir="s" state="M"/>
    <connection from=":C0_w2" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c3" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c3" fromLane="0" toLane="0" tl="C1" linkIndex="15" dir="s" state="M"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" tl="C1" linkIndex="12" dir="s" state="M"/>
    <connection from=":C1_w1" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" tl="C1" linkIndex="13" dir="s" state="M"/>
    <connection from=":C1_w2" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w3" to=":C1_c2" fromLane="0" toLane="0" tl="C1" linkIndex="14" dir="s" state="M"/>
    <connection from=":C1_w3" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c1" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c3" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to=":C2_c3" fromLane="0" toLane="0" tl="C2" linkIndex="15" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" tl="C2" linkIndex="12" dir="s" state="M"/>
    <connection from=":C2_w1" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w2" to=":C2_c1" fromLane="0" toLane="0" tl="C2" linkIndex="13" dir="s" state="M"/>
    <connection from=":C2_w2" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w3" to=":C2_c2" fromLane="0" toLane="0" tl="C2" linkIndex="14" dir="s" state="M"/>
    <connection from=":C2_w3" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c0" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c1" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c2" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_c3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w0" to=":C3_c3" fromLane="0" toLane="0" tl="C3" linkIndex="15" dir="s" state="M"/>
    <connection from=":C3_w0" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4C3" to=":C3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w1" to=":C3_c0" fromLane="0" toLane="0" tl="C3" linkIndex="12" dir="s" state="M"/>
    <connection from=":C3_w1" to="C3C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3C3" to=":C3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w2" to=":C3_c1" fromLane="0" toLane="0" tl="C3" linkIndex="13" dir="s" state="M"/>
    <connection from=":C3_w2" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C3" to=":C3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_w3" to=":C3_c2" fromLane="0" toLane="0" tl="C3" linkIndex="14" dir="s" state="M"/>
    <connection from=":C3_w3" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B3C3" to=":C3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c0" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c1" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_c2" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w0" to=":C4_c2" fromLane="0" toLane="0" tl="C4" linkIndex="8" dir="s" state="M"/>
    <connection from=":C4_w0" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4C4" to=":C4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w1" to=":C4_c0" fromLane="0" toLane="0" tl="C4" linkIndex="6" dir="s" state="M"/>
    <connection from=":C4_w1" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3C4" to=":C4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_w2" to=":C4_c1" fromLane="0" toLane="0" tl="C4" linkIndex="7" dir="s" state="M"/>
    <connection from=":C4_w2" to="C4C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B4C4" to=":C4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c1" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_c2" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w0" to=":D0_c2" fromLane="0" toLane="0" tl="D0" linkIndex="8" dir="s" state="M"/>
    <connection from=":D0_w0" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D0" to=":D0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w1" to=":D0_c0" fromLane="0" toLane="0" tl="D0" linkIndex="6" dir="s" state="M"/>
    <connection from=":D0_w1" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0D0" to=":D0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_w2" to=":D0_c1" fromLane="0" toLane="0" tl="D0" linkIndex="7" dir="s" state="M"/>
    <connection from=":D0_w2" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0D0" to=":D0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c0" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c2" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_c3" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w0" to=":D1_c3" fromLane="0" toLane="0" tl="D1" linkIndex="15" dir="s" state="M"/>
    <connection from=":D1_w0" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D1" to=":D1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w1" to=":D1_c0" fromLane="0" toLane="0" tl="D1" linkIndex="12" dir="s" state="M"/>
    <connection from=":D1_w1" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1D1" to=":D1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w2" to=":D1_c1" fromLane="0" toLane="0" tl="D1" linkIndex="13" dir="s" state="M"/>
    <connection from=":D1_w2" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0D1" to=":D1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_w3" to=":D1_c2" fromLane="0" toLane="0" tl="D1" linkIndex="14" dir="s" state="M"/>
    <connection from=":D1_w3" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1D1" to=":D1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c0" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c1" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_c3" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w0" to=":D2_c3" fromLane="0" toLane="0" tl="D2" linkIndex="15" dir="s" state="M"/>
    <connection from=":D2_w0" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D2" to=":D2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w1" to=":D2_c0" fromLane="0" toLane="0" tl="D2" linkIndex="12" dir="s" state="M"/>
    <connection from=":D2_w1" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2D2" to=":D2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w2" to=":D2_c1" fromLane="0" toLane="0" tl="D2" linkIndex="13" dir="s" state="M"/>
    <connection from=":D2_w2" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1D2" to=":D2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_w3" to=":D2_c2" fromLane="0" toLane="0" tl="D2" linkIndex="14" dir="s" state="M"/>
    <connection from=":D2_w3" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2D2" to=":D2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c0" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c1" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c2" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_c3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w0" to=":D3_c3" fromLane="0" toLane="0" tl="D3" linkIndex="15" dir="s" state="M"/>
    <connection from=":D3_w0" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4D3" to=":D3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w1" to=":D3_c0" fromLane="0" toLane="0" tl="D3" linkIndex="12" dir="s" state="M"/>
    <connection from=":D3_w1" to="D3D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3D3" to=":D3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w2" to=":D3_c1" fromLane="0" toLane="0" tl="D3" linkIndex="13" dir="s" state="M"/>
    <connection from=":D3_w2" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2D3" to=":D3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_w3" to=":D3_c2" fromLane="0" toLane="0" tl="D3" linkIndex="14" dir="s" state="M"/>
    <connection from=":D3_w3" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C3D3" to=":D3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c0" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c1" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_c2" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w0" to=":D4_c2" fromLane="0" toLane="0" tl="D4" linkIndex="8" dir="s" state="M"/>
    <connection from=":D4_w0" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4D4" to=":D4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w1" to=":D4_c0" fromLane="0" toLane="0" tl="D4" linkIndex="6" dir="s" state="M"/>
    <connection from=":D4_w1" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3D4" to=":D4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_w2" to=":D4_c1" fromLane="0" toLane="0" tl="D4" linkIndex="7" dir="s" state="M"/>
    <connection from=":D4_w2" to="D4D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C4D4" to=":D4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_c0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w0" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_w1" to=":E0_c0" fromLane="0" toLane="0" tl="E0" linkIndex="2" dir="s" state="M"/>
    <connection from=":E0_w1" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D0E0" to=":E0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c0" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_c2" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to=":E1_c2" fromLane="0" toLane="0" tl="E1" linkIndex="8" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w1" to=":E1_c0" fromLane="0" toLane="0" tl="E1" linkIndex="6" dir="s" state="M"/>
    <connection from=":E1_w1" to="E1E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0E1" to=":E1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w2" to=":E1_c1" fromLane="0" toLane="0" tl="E1" linkIndex="7" dir="s" state="M"/>
    <connection from=":E1_w2" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D1E1" to=":E1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c0" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c1" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_c2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to=":E2_c2" fromLane="0" toLane="0" tl="E2" linkIndex="8" dir="s" state="M"/>
    <connection from=":E2_w0" to="E2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w1" to=":E2_c0" fromLane="0" toLane="0" tl="E2" linkIndex="6" dir="s" state="M"/>
    <connection from=":E2_w1" to="E2E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1E2" to=":E2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w2" to=":E2_c1" fromLane="0" toLane="0" tl="E2" linkIndex="7" dir="s" state="M"/>
    <connection from=":E2_w2" to="E2E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2E2" to=":E2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c0" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c1" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_c2" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to=":E3_c2" fromLane="0" toLane="0" tl="E3" linkIndex="8" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E4E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w1" to=":E3_c0" fromLane="0" toLane="0" tl="E3" linkIndex="6" dir="s" state="M"/>
    <connection from=":E3_w1" to="E3E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2E3" to=":E3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w2" to=":E3_c1" fromLane="0" toLane="0" tl="E3" linkIndex="7" dir="s" state="M"/>
    <connection from=":E3_w2" to="E3E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D3E3" to=":E3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_c0" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w0" to="E4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3E4" to=":E4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E4_w1" to=":E4_c0" fromLane="0" toLane="0" tl="E4" linkIndex="2" dir="s" state="M"/>
    <connection from=":E4_w1" to="E4E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D4E4" to=":E4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
