<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T10:33:00.626390+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town02.nod.xml"/>
        <edge-files value="town02.edg.xml"/>
    </input>

    <output>
        <output-file value="town02.net.xml.tmp.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,350.00,260.00" origBoundary="0.00,0.00,350.00,260.00" projParameter="!"/>

    <edge id=":n01_0" function="internal">
        <lane id=":n01_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,91.20 -1.60,68.80"/>
    </edge>
    <edge id=":n01_1" function="internal">
        <lane id=":n01_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,91.20 -0.89,86.24"/>
    </edge>
    <edge id=":n01_6" function="internal">
        <lane id=":n01_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,86.24 -0.80,85.60 1.60,81.60 5.60,79.20 11.20,78.40"/>
    </edge>
    <edge id=":n01_2" function="internal">
        <lane id=":n01_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,81.60 7.00,82.20 4.00,84.00 2.20,87.00 2.17,87.20"/>
    </edge>
    <edge id=":n01_3" function="internal">
        <lane id=":n01_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,81.60 5.60,80.80 1.60,78.40 -0.80,74.40 -1.03,72.80"/>
    </edge>
    <edge id=":n01_7" function="internal">
        <lane id=":n01_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,87.20 1.60,91.20"/>
    </edge>
    <edge id=":n01_8" function="internal">
        <lane id=":n01_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,72.80 -1.60,68.80"/>
    </edge>
    <edge id=":n01_4" function="internal">
        <lane id=":n01_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,68.80 2.20,73.00 4.00,76.00 7.00,77.80 7.20,77.83"/>
    </edge>
    <edge id=":n01_5" function="internal">
        <lane id=":n01_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,68.80 1.60,91.20"/>
    </edge>
    <edge id=":n01_9" function="internal">
        <lane id=":n01_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,77.83 11.20,78.40"/>
    </edge>
    <edge id=":n01_c0" function="crossing" crossingEdges="n01ton02 n02ton01">
        <lane id=":n01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,89.20 -3.20,89.20" outlineShape="3.20,91.20 -3.20,91.20 -3.20,87.20 3.94,87.20 3.42,88.76"/>
    </edge>
    <edge id=":n01_c1" function="crossing" crossingEdges="n01ton11 n11ton01">
        <lane id=":n01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,76.80 9.20,83.20" outlineShape="11.20,76.70 11.20,83.30 8.76,83.42 7.20,83.94 7.20,76.06 8.76,76.58"/>
    </edge>
    <edge id=":n01_c2" function="crossing" crossingEdges="n01ton10 n10ton01">
        <lane id=":n01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,70.80 3.20,70.80" outlineShape="-3.20,68.80 3.20,68.80 3.42,71.24 3.94,72.80 -3.20,72.80"/>
    </edge>
    <edge id=":n01_w0" function="walkingarea">
        <lane id=":n01_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,72.80 -3.20,68.80 -5.20,68.80 -5.20,91.20 -3.20,91.20 -3.20,87.20"/>
    </edge>
    <edge id=":n01_w1" function="walkingarea">
        <lane id=":n01_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,91.20 5.20,91.20 11.20,85.20 11.20,83.20 8.76,83.42 6.76,84.09 5.20,85.20 4.09,86.76 3.42,88.76"/>
    </edge>
    <edge id=":n01_w2" function="walkingarea">
        <lane id=":n01_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,76.80 11.20,74.80 5.20,68.80 3.20,68.80 3.42,71.24 4.09,73.24 5.20,74.80 6.76,75.91 8.76,76.58"/>
    </edge>
    <edge id=":n02_0" function="internal">
        <lane id=":n02_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,201.20 -1.60,178.80"/>
    </edge>
    <edge id=":n02_1" function="internal">
        <lane id=":n02_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,201.20 -0.89,196.24"/>
    </edge>
    <edge id=":n02_6" function="internal">
        <lane id=":n02_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,196.24 -0.80,195.60 1.60,191.60 5.60,189.20 11.20,188.40"/>
    </edge>
    <edge id=":n02_2" function="internal">
        <lane id=":n02_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,191.60 7.00,192.20 4.00,194.00 2.20,197.00 2.17,197.20"/>
    </edge>
    <edge id=":n02_3" function="internal">
        <lane id=":n02_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,191.60 5.60,190.80 1.60,188.40 -0.80,184.40 -1.03,182.80"/>
    </edge>
    <edge id=":n02_7" function="internal">
        <lane id=":n02_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,197.20 1.60,201.20"/>
    </edge>
    <edge id=":n02_8" function="internal">
        <lane id=":n02_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,182.80 -1.60,178.80"/>
    </edge>
    <edge id=":n02_4" function="internal">
        <lane id=":n02_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,178.80 2.20,183.00 4.00,186.00 7.00,187.80 7.20,187.83"/>
    </edge>
    <edge id=":n02_5" function="internal">
        <lane id=":n02_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,178.80 1.60,201.20"/>
    </edge>
    <edge id=":n02_9" function="internal">
        <lane id=":n02_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,187.83 11.20,188.40"/>
    </edge>
    <edge id=":n02_c0" function="crossing" crossingEdges="n02ton13 n13ton02">
        <lane id=":n02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,199.20 -3.20,199.20" outlineShape="3.20,201.20 -3.20,201.20 -3.20,197.20 3.94,197.20 3.42,198.76"/>
    </edge>
    <edge id=":n02_c1" function="crossing" crossingEdges="n02ton12 n12ton02">
        <lane id=":n02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,186.80 9.20,193.20" outlineShape="11.20,186.70 11.20,193.30 8.76,193.42 7.20,193.94 7.20,186.06 8.76,186.58"/>
    </edge>
    <edge id=":n02_c2" function="crossing" crossingEdges="n02ton01 n01ton02">
        <lane id=":n02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,180.80 3.20,180.80" outlineShape="-3.20,178.80 3.20,178.80 3.42,181.24 3.94,182.80 -3.20,182.80"/>
    </edge>
    <edge id=":n02_w0" function="walkingarea">
        <lane id=":n02_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,182.80 -3.20,178.80 -5.20,178.80 -5.20,201.20 -3.20,201.20 -3.20,197.20"/>
    </edge>
    <edge id=":n02_w1" function="walkingarea">
        <lane id=":n02_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,201.20 5.20,201.20 11.20,195.20 11.20,193.20 8.76,193.42 6.76,194.09 5.20,195.20 4.09,196.76 3.42,198.76"/>
    </edge>
    <edge id=":n02_w2" function="walkingarea">
        <lane id=":n02_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,186.80 11.20,184.80 5.20,178.80 3.20,178.80 3.42,181.24 4.09,183.24 5.20,184.80 6.76,185.91 8.76,186.58"/>
    </edge>
    <edge id=":n10_0" function="internal">
        <lane id=":n10_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.40,11.20 87.80,7.00 86.00,4.00 83.00,2.20 82.80,2.17"/>
    </edge>
    <edge id=":n10_1" function="internal">
        <lane id=":n10_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="88.40,11.20 89.20,5.60 91.60,1.60 95.60,-0.80 97.20,-1.03"/>
    </edge>
    <edge id=":n10_6" function="internal">
        <lane id=":n10_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="82.80,2.17 78.80,1.60"/>
    </edge>
    <edge id=":n10_7" function="internal">
        <lane id=":n10_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="97.20,-1.03 101.20,-1.60"/>
    </edge>
    <edge id=":n10_2" function="internal">
        <lane id=":n10_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.20,1.60 97.00,2.20 94.00,4.00 92.20,7.00 92.17,7.20"/>
    </edge>
    <edge id=":n10_3" function="internal">
        <lane id=":n10_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.20,1.60 78.80,1.60"/>
    </edge>
    <edge id=":n10_8" function="internal">
        <lane id=":n10_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.17,7.20 91.60,11.20"/>
    </edge>
    <edge id=":n10_4" function="internal">
        <lane id=":n10_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="78.80,-1.60 101.20,-1.60"/>
    </edge>
    <edge id=":n10_5" function="internal">
        <lane id=":n10_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="78.80,-1.60 83.76,-0.89"/>
    </edge>
    <edge id=":n10_9" function="internal">
        <lane id=":n10_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="83.76,-0.89 84.40,-0.80 88.40,1.60 90.80,5.60 91.60,11.20"/>
    </edge>
    <edge id=":n10_c0" function="crossing" crossingEdges="n10ton11 n11ton10">
        <lane id=":n10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,9.20 86.80,9.20" outlineShape="93.30,11.20 86.70,11.20 86.58,8.76 86.06,7.20 93.94,7.20 93.42,8.76"/>
    </edge>
    <edge id=":n10_c1" function="crossing" crossingEdges="n10ton20 n20ton10">
        <lane id=":n10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="99.20,-3.20 99.20,3.20" outlineShape="101.20,-3.20 101.20,3.20 98.76,3.42 97.20,3.94 97.20,-3.20"/>
    </edge>
    <edge id=":n10_c2" function="crossing" crossingEdges="n10ton01 n01ton10">
        <lane id=":n10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,3.20 80.80,-3.20" outlineShape="78.80,3.20 78.80,-3.20 82.80,-3.20 82.80,3.94 81.24,3.42"/>
    </edge>
    <edge id=":n10_w0" function="walkingarea">
        <lane id=":n10_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="78.80,3.20 78.80,5.20 84.80,11.20 86.80,11.20 86.58,8.76 85.91,6.76 84.80,5.20 83.24,4.09 81.24,3.42"/>
    </edge>
    <edge id=":n10_w1" function="walkingarea">
        <lane id=":n10_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="93.20,11.20 95.20,11.20 101.20,5.20 101.20,3.20 98.76,3.42 96.76,4.09 95.20,5.20 94.09,6.76 93.42,8.76"/>
    </edge>
    <edge id=":n10_w2" function="walkingarea">
        <lane id=":n10_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="97.20,-3.20 101.20,-3.20 101.20,-5.20 78.80,-5.20 78.80,-3.20 82.80,-3.20"/>
    </edge>
    <edge id=":n11_0" function="internal">
        <lane id=":n11_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.40,91.20 87.80,87.00 86.00,84.00 83.00,82.20 82.80,82.17"/>
    </edge>
    <edge id=":n11_1" function="internal">
        <lane id=":n11_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.40,91.20 88.40,68.80"/>
    </edge>
    <edge id=":n11_2" function="internal">
        <lane id=":n11_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.40,91.20 89.11,86.24"/>
    </edge>
    <edge id=":n11_12" function="internal">
        <lane id=":n11_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="82.80,82.17 78.80,81.60"/>
    </edge>
    <edge id=":n11_13" function="internal">
        <lane id=":n11_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="89.11,86.24 89.20,85.60 91.60,81.60 95.60,79.20 101.20,78.40"/>
    </edge>
    <edge id=":n11_3" function="internal">
        <lane id=":n11_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.20,81.60 97.00,82.20 94.00,84.00 92.20,87.00 92.17,87.20"/>
    </edge>
    <edge id=":n11_4" function="internal">
        <lane id=":n11_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.20,81.60 78.80,81.60"/>
    </edge>
    <edge id=":n11_5" function="internal">
        <lane id=":n11_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.20,81.60 96.24,80.89"/>
    </edge>
    <edge id=":n11_14" function="internal">
        <lane id=":n11_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.17,87.20 91.60,91.20"/>
    </edge>
    <edge id=":n11_15" function="internal">
        <lane id=":n11_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="96.24,80.89 95.60,80.80 91.60,78.40 89.20,74.40 88.40,68.80"/>
    </edge>
    <edge id=":n11_6" function="internal">
        <lane id=":n11_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="91.60,68.80 92.20,73.00 94.00,76.00 97.00,77.80 97.20,77.83"/>
    </edge>
    <edge id=":n11_7" function="internal">
        <lane id=":n11_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="91.60,68.80 91.60,91.20"/>
    </edge>
    <edge id=":n11_8" function="internal">
        <lane id=":n11_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="91.60,68.80 90.89,73.76"/>
    </edge>
    <edge id=":n11_16" function="internal">
        <lane id=":n11_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.20,77.83 101.20,78.40"/>
    </edge>
    <edge id=":n11_17" function="internal">
        <lane id=":n11_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="90.89,73.76 90.80,74.40 88.40,78.40 84.40,80.80 78.80,81.60"/>
    </edge>
    <edge id=":n11_9" function="internal">
        <lane id=":n11_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="78.80,78.40 83.00,77.80 86.00,76.00 87.80,73.00 87.83,72.80"/>
    </edge>
    <edge id=":n11_10" function="internal">
        <lane id=":n11_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="78.80,78.40 101.20,78.40"/>
    </edge>
    <edge id=":n11_11" function="internal">
        <lane id=":n11_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="78.80,78.40 83.76,79.11"/>
    </edge>
    <edge id=":n11_18" function="internal">
        <lane id=":n11_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="87.83,72.80 88.40,68.80"/>
    </edge>
    <edge id=":n11_19" function="internal">
        <lane id=":n11_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="83.76,79.11 84.40,79.20 88.40,81.60 90.80,85.60 91.60,91.20"/>
    </edge>
    <edge id=":n11_c0" function="crossing" crossingEdges="n11ton12 n12ton11">
        <lane id=":n11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,89.20 86.80,89.20" outlineShape="93.30,91.20 86.70,91.20 86.58,88.76 86.06,87.20 93.94,87.20 93.42,88.76"/>
    </edge>
    <edge id=":n11_c1" function="crossing" crossingEdges="n11ton21 n21ton11">
        <lane id=":n11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="99.20,76.80 99.20,83.20" outlineShape="101.20,76.70 101.20,83.30 98.76,83.42 97.20,83.94 97.20,76.06 98.76,76.58"/>
    </edge>
    <edge id=":n11_c2" function="crossing" crossingEdges="n11ton10 n10ton11">
        <lane id=":n11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,70.80 93.20,70.80" outlineShape="86.70,68.80 93.30,68.80 93.42,71.24 93.94,72.80 86.06,72.80 86.58,71.24"/>
    </edge>
    <edge id=":n11_c3" function="crossing" crossingEdges="n11ton01 n01ton11">
        <lane id=":n11_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,83.20 80.80,76.80" outlineShape="78.80,83.30 78.80,76.70 81.24,76.58 82.80,76.06 82.80,83.94 81.24,83.42"/>
    </edge>
    <edge id=":n11_w0" function="walkingarea">
        <lane id=":n11_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="78.80,83.20 78.80,85.20 84.80,91.20 86.80,91.20 86.58,88.76 85.91,86.76 84.80,85.20 83.24,84.09 81.24,83.42"/>
    </edge>
    <edge id=":n11_w1" function="walkingarea">
        <lane id=":n11_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="93.20,91.20 95.20,91.20 101.20,85.20 101.20,83.20 98.76,83.42 96.76,84.09 95.20,85.20 94.09,86.76 93.42,88.76"/>
    </edge>
    <edge id=":n11_w2" function="walkingarea">
        <lane id=":n11_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="101.20,76.80 101.20,74.80 95.20,68.80 93.20,68.80 93.42,71.24 94.09,73.24 95.20,74.80 96.76,75.91 98.76,76.58"/>
    </edge>
    <edge id=":n11_w3" function="walkingarea">
        <lane id=":n11_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="86.80,68.80 84.80,68.80 78.80,74.80 78.80,76.80 81.24,76.58 83.24,75.91 84.80,74.80 85.91,73.24 86.58,71.24"/>
    </edge>
    <edge id=":n12_0" function="internal">
        <lane id=":n12_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.40,201.20 87.80,197.00 86.00,194.00 83.00,192.20 82.80,192.17"/>
    </edge>
    <edge id=":n12_1" function="internal">
        <lane id=":n12_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.40,201.20 88.40,178.80"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="82.80,192.17 78.80,191.60"/>
    </edge>
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="91.60,178.80 91.60,201.20"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="91.60,178.80 90.89,183.76"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="90.89,183.76 90.80,184.40 88.40,188.40 84.40,190.80 78.80,191.60"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="78.80,188.40 83.00,187.80 86.00,186.00 87.80,183.00 87.83,182.80"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="78.80,188.40 84.40,189.20 88.40,191.60 90.80,195.60 91.03,197.20"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="87.83,182.80 88.40,178.80"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="91.03,197.20 91.60,201.20"/>
    </edge>
    <edge id=":n12_c0" function="crossing" crossingEdges="n12ton13 n13ton12">
        <lane id=":n12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,199.20 86.80,199.20" outlineShape="93.30,201.20 86.70,201.20 86.58,198.76 86.06,197.20 93.20,197.20"/>
    </edge>
    <edge id=":n12_c1" function="crossing" crossingEdges="n12ton11 n11ton12">
        <lane id=":n12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,180.80 93.20,180.80" outlineShape="86.70,178.80 93.30,178.80 93.20,182.80 86.06,182.80 86.58,181.24"/>
    </edge>
    <edge id=":n12_c2" function="crossing" crossingEdges="n12ton02 n02ton12">
        <lane id=":n12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,193.20 80.80,186.80" outlineShape="78.80,193.30 78.80,186.70 81.24,186.58 82.80,186.06 82.80,193.94 81.24,193.42"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="78.80,193.20 78.80,195.20 84.80,201.20 86.80,201.20 86.58,198.76 85.91,196.76 84.80,195.20 83.24,194.09 81.24,193.42"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="93.20,197.20 93.20,201.20 95.20,201.20 95.20,178.80 93.20,178.80 93.20,182.80"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="86.80,178.80 84.80,178.80 78.80,184.80 78.80,186.80 81.24,186.58 83.24,185.91 84.80,184.80 85.91,183.24 86.58,181.24"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.20,261.60 78.80,261.60"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.20,261.60 96.24,260.89"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="96.24,260.89 95.60,260.80 91.60,258.40 89.20,254.40 88.40,248.80"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="91.60,248.80 92.20,253.00 94.00,256.00 97.00,257.80 97.20,257.83"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="91.60,248.80 90.80,254.40 88.40,258.40 84.40,260.80 82.80,261.03"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.20,257.83 101.20,258.40"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="82.80,261.03 78.80,261.60"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="78.80,258.40 83.00,257.80 86.00,256.00 87.80,253.00 87.83,252.80"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="78.80,258.40 101.20,258.40"/>
    </edge>
    <edge id=":n13_9" function="internal">
        <lane id=":n13_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="87.83,252.80 88.40,248.80"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="n13ton23 n23ton13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="99.20,256.80 99.20,263.20" outlineShape="101.20,256.80 101.20,263.20 97.20,263.20 97.20,256.06 98.76,256.58"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="n13ton12 n12ton13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,250.80 93.20,250.80" outlineShape="86.70,248.80 93.30,248.80 93.42,251.24 93.94,252.80 86.06,252.80 86.58,251.24"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="n13ton02 n02ton13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,263.20 80.80,256.80" outlineShape="78.80,263.20 78.80,256.80 81.24,256.58 82.80,256.06 82.80,263.20"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="82.80,263.20 78.80,263.20 78.80,265.20 101.20,265.20 101.20,263.20 97.20,263.20"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="101.20,256.80 101.20,254.80 95.20,248.80 93.20,248.80 93.42,251.24 94.09,253.24 95.20,254.80 96.76,255.91 98.76,256.58"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="86.80,248.80 84.80,248.80 78.80,254.80 78.80,256.80 81.24,256.58 83.24,255.91 84.80,254.80 85.91,253.24 86.58,251.24"/>
    </edge>
    <edge id=":n20_0" function="internal">
        <lane id=":n20_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="168.40,11.20 167.80,7.00 166.00,4.00 163.00,2.20 162.80,2.17"/>
    </edge>
    <edge id=":n20_1" function="internal">
        <lane id=":n20_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="168.40,11.20 169.20,5.60 171.60,1.60 175.60,-0.80 177.20,-1.03"/>
    </edge>
    <edge id=":n20_6" function="internal">
        <lane id=":n20_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="162.80,2.17 158.80,1.60"/>
    </edge>
    <edge id=":n20_7" function="internal">
        <lane id=":n20_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="177.20,-1.03 181.20,-1.60"/>
    </edge>
    <edge id=":n20_2" function="internal">
        <lane id=":n20_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="181.20,1.60 177.00,2.20 174.00,4.00 172.20,7.00 172.17,7.20"/>
    </edge>
    <edge id=":n20_3" function="internal">
        <lane id=":n20_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="181.20,1.60 158.80,1.60"/>
    </edge>
    <edge id=":n20_8" function="internal">
        <lane id=":n20_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="172.17,7.20 171.60,11.20"/>
    </edge>
    <edge id=":n20_4" function="internal">
        <lane id=":n20_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="158.80,-1.60 181.20,-1.60"/>
    </edge>
    <edge id=":n20_5" function="internal">
        <lane id=":n20_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="158.80,-1.60 163.76,-0.89"/>
    </edge>
    <edge id=":n20_9" function="internal">
        <lane id=":n20_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="163.76,-0.89 164.40,-0.80 168.40,1.60 170.80,5.60 171.60,11.20"/>
    </edge>
    <edge id=":n20_c0" function="crossing" crossingEdges="n20ton21 n21ton20">
        <lane id=":n20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,9.20 166.80,9.20" outlineShape="173.30,11.20 166.70,11.20 166.58,8.76 166.06,7.20 173.94,7.20 173.42,8.76"/>
    </edge>
    <edge id=":n20_c1" function="crossing" crossingEdges="n20ton30 n30ton20">
        <lane id=":n20_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.20,-3.20 179.20,3.20" outlineShape="181.20,-3.20 181.20,3.20 178.76,3.42 177.20,3.94 177.20,-3.20"/>
    </edge>
    <edge id=":n20_c2" function="crossing" crossingEdges="n20ton10 n10ton20">
        <lane id=":n20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="160.80,3.20 160.80,-3.20" outlineShape="158.80,3.20 158.80,-3.20 162.80,-3.20 162.80,3.94 161.24,3.42"/>
    </edge>
    <edge id=":n20_w0" function="walkingarea">
        <lane id=":n20_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="158.80,3.20 158.80,5.20 164.80,11.20 166.80,11.20 166.58,8.76 165.91,6.76 164.80,5.20 163.24,4.09 161.24,3.42"/>
    </edge>
    <edge id=":n20_w1" function="walkingarea">
        <lane id=":n20_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="173.20,11.20 175.20,11.20 181.20,5.20 181.20,3.20 178.76,3.42 176.76,4.09 175.20,5.20 174.09,6.76 173.42,8.76"/>
    </edge>
    <edge id=":n20_w2" function="walkingarea">
        <lane id=":n20_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="177.20,-3.20 181.20,-3.20 181.20,-5.20 158.80,-5.20 158.80,-3.20 162.80,-3.20"/>
    </edge>
    <edge id=":n21_0" function="internal">
        <lane id=":n21_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="181.20,81.60 158.80,81.60"/>
    </edge>
    <edge id=":n21_1" function="internal">
        <lane id=":n21_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="181.20,81.60 176.24,80.89"/>
    </edge>
    <edge id=":n21_6" function="internal">
        <lane id=":n21_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="176.24,80.89 175.60,80.80 171.60,78.40 169.20,74.40 168.40,68.80"/>
    </edge>
    <edge id=":n21_2" function="internal">
        <lane id=":n21_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="171.60,68.80 172.20,73.00 174.00,76.00 177.00,77.80 177.20,77.83"/>
    </edge>
    <edge id=":n21_3" function="internal">
        <lane id=":n21_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="171.60,68.80 170.80,74.40 168.40,78.40 164.40,80.80 162.80,81.03"/>
    </edge>
    <edge id=":n21_7" function="internal">
        <lane id=":n21_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="177.20,77.83 181.20,78.40"/>
    </edge>
    <edge id=":n21_8" function="internal">
        <lane id=":n21_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="162.80,81.03 158.80,81.60"/>
    </edge>
    <edge id=":n21_4" function="internal">
        <lane id=":n21_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="158.80,78.40 163.00,77.80 166.00,76.00 167.80,73.00 167.83,72.80"/>
    </edge>
    <edge id=":n21_5" function="internal">
        <lane id=":n21_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="158.80,78.40 181.20,78.40"/>
    </edge>
    <edge id=":n21_9" function="internal">
        <lane id=":n21_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="167.83,72.80 168.40,68.80"/>
    </edge>
    <edge id=":n21_c0" function="crossing" crossingEdges="n21ton31 n31ton21">
        <lane id=":n21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.20,76.80 179.20,83.20" outlineShape="181.20,76.70 181.20,83.30 177.20,83.20 177.20,76.06 178.76,76.58"/>
    </edge>
    <edge id=":n21_c1" function="crossing" crossingEdges="n21ton20 n20ton21">
        <lane id=":n21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,70.80 173.20,70.80" outlineShape="166.70,68.80 173.30,68.80 173.42,71.24 173.94,72.80 166.06,72.80 166.58,71.24"/>
    </edge>
    <edge id=":n21_c2" function="crossing" crossingEdges="n21ton11 n11ton21">
        <lane id=":n21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="160.80,83.20 160.80,76.80" outlineShape="158.80,83.30 158.80,76.70 161.24,76.58 162.80,76.06 162.80,83.20"/>
    </edge>
    <edge id=":n21_w0" function="walkingarea">
        <lane id=":n21_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="162.80,83.20 158.80,83.20 158.80,85.20 181.20,85.20 181.20,83.20 177.20,83.20"/>
    </edge>
    <edge id=":n21_w1" function="walkingarea">
        <lane id=":n21_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="181.20,76.80 181.20,74.80 175.20,68.80 173.20,68.80 173.42,71.24 174.09,73.24 175.20,74.80 176.76,75.91 178.76,76.58"/>
    </edge>
    <edge id=":n21_w2" function="walkingarea">
        <lane id=":n21_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="166.80,68.80 164.80,68.80 158.80,74.80 158.80,76.80 161.24,76.58 163.24,75.91 164.80,74.80 165.91,73.24 166.58,71.24"/>
    </edge>
    <edge id=":n22_0" function="internal">
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="168.40,195.20 168.82,192.22 170.10,190.10 172.23,188.83 175.20,188.40"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="175.20,191.60 173.62,191.82 172.50,192.50 171.82,193.62 171.60,195.20"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="n22ton23 n23ton22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,193.20 166.80,193.20" outlineShape="173.30,195.20 166.70,195.20 165.36,191.20 165.09,192.02 164.80,195.20 166.80,195.20 166.80,191.20 173.20,191.20 175.20,193.20 174.59,193.26 174.09,193.42 173.70,193.70 173.42,194.09 173.26,194.59"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="175.20,186.80 175.20,184.80 172.02,185.09 169.42,185.96 167.40,187.40 165.96,189.42 165.09,192.02 164.80,195.20 166.80,195.20 167.03,192.63 167.73,190.53 168.90,188.90 170.53,187.73 172.63,187.03"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="173.20,195.20 175.20,195.20 175.20,193.20 174.59,193.26 174.09,193.42 173.70,193.70 173.42,194.09 173.26,194.59"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="181.20,261.60 158.80,261.60"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="181.20,261.60 176.24,260.89"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="176.24,260.89 175.60,260.80 171.60,258.40 169.20,254.40 168.40,248.80"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="171.60,248.80 172.20,253.00 174.00,256.00 177.00,257.80 177.20,257.83"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="171.60,248.80 170.80,254.40 168.40,258.40 164.40,260.80 162.80,261.03"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="177.20,257.83 181.20,258.40"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="162.80,261.03 158.80,261.60"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="158.80,258.40 163.00,257.80 166.00,256.00 167.80,253.00 167.83,252.80"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="158.80,258.40 181.20,258.40"/>
    </edge>
    <edge id=":n23_9" function="internal">
        <lane id=":n23_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="167.83,252.80 168.40,248.80"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="n23ton33 n33ton23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.20,256.80 179.20,263.20" outlineShape="181.20,256.80 181.20,263.20 177.20,263.20 177.20,256.06 178.76,256.58"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="n23ton22 n22ton23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,250.80 173.20,250.80" outlineShape="166.70,248.80 173.30,248.80 173.42,251.24 173.94,252.80 166.06,252.80 166.58,251.24"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="n23ton13 n13ton23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="160.80,263.20 160.80,256.80" outlineShape="158.80,263.20 158.80,256.80 161.24,256.58 162.80,256.06 162.80,263.20"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="162.80,263.20 158.80,263.20 158.80,265.20 181.20,265.20 181.20,263.20 177.20,263.20"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="181.20,256.80 181.20,254.80 175.20,248.80 173.20,248.80 173.42,251.24 174.09,253.24 175.20,254.80 176.76,255.91 178.76,256.58"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="166.80,248.80 164.80,248.80 158.80,254.80 158.80,256.80 161.24,256.58 163.24,255.91 164.80,254.80 165.91,253.24 166.58,251.24"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" shape="282.00,1.60 278.00,1.60"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" shape="278.00,-1.60 282.00,-1.60"/>
    </edge>
    <edge id=":n30_c0" function="crossing" crossingEdges="n30ton41 n41ton30">
        <lane id=":n30_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="280.00,-3.20 280.00,3.20" outlineShape="282.00,-3.20 282.00,3.20 278.00,4.20 278.00,5.20 282.00,5.20 282.00,3.20 278.00,3.20 278.00,-3.20"/>
    </edge>
    <edge id=":n30_w0" function="walkingarea">
        <lane id=":n30_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="278.00,3.20 278.00,5.20 282.00,5.20 282.00,3.20 278.00,3.20"/>
    </edge>
    <edge id=":n30_w1" function="walkingarea">
        <lane id=":n30_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="278.00,-3.20 282.00,-3.20 282.00,-5.20 278.00,-5.20 278.00,-3.20"/>
    </edge>
    <edge id=":n31_0" function="internal">
        <lane id=":n31_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="278.40,91.20 277.80,87.00 276.00,84.00 273.00,82.20 272.80,82.17"/>
    </edge>
    <edge id=":n31_1" function="internal">
        <lane id=":n31_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="278.40,91.20 279.20,85.60 281.60,81.60 285.60,79.20 287.20,78.97"/>
    </edge>
    <edge id=":n31_6" function="internal">
        <lane id=":n31_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="272.80,82.17 268.80,81.60"/>
    </edge>
    <edge id=":n31_7" function="internal">
        <lane id=":n31_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="287.20,78.97 291.20,78.40"/>
    </edge>
    <edge id=":n31_2" function="internal">
        <lane id=":n31_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="291.20,81.60 287.00,82.20 284.00,84.00 282.20,87.00 282.17,87.20"/>
    </edge>
    <edge id=":n31_3" function="internal">
        <lane id=":n31_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="291.20,81.60 268.80,81.60"/>
    </edge>
    <edge id=":n31_8" function="internal">
        <lane id=":n31_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="282.17,87.20 281.60,91.20"/>
    </edge>
    <edge id=":n31_4" function="internal">
        <lane id=":n31_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="268.80,78.40 291.20,78.40"/>
    </edge>
    <edge id=":n31_5" function="internal">
        <lane id=":n31_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="268.80,78.40 273.76,79.11"/>
    </edge>
    <edge id=":n31_9" function="internal">
        <lane id=":n31_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="273.76,79.11 274.40,79.20 278.40,81.60 280.80,85.60 281.60,91.20"/>
    </edge>
    <edge id=":n31_c0" function="crossing" crossingEdges="n31ton32 n32ton31">
        <lane id=":n31_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="283.20,89.20 276.80,89.20" outlineShape="283.20,91.20 276.80,91.20 276.58,88.76 276.06,87.20 283.94,87.20 283.42,88.76"/>
    </edge>
    <edge id=":n31_c1" function="crossing" crossingEdges="n31ton41 n41ton31">
        <lane id=":n31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.20,76.80 289.20,83.20" outlineShape="291.20,76.70 291.20,83.30 288.76,83.42 287.20,83.94 287.20,76.80"/>
    </edge>
    <edge id=":n31_c2" function="crossing" crossingEdges="n31ton21 n21ton31">
        <lane id=":n31_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="270.80,83.20 270.80,76.80" outlineShape="268.80,83.30 268.80,76.70 272.80,76.80 272.80,83.94 271.24,83.42"/>
    </edge>
    <edge id=":n31_w0" function="walkingarea">
        <lane id=":n31_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="268.80,83.20 268.80,85.20 274.80,91.20 276.80,91.20 276.58,88.76 275.91,86.76 274.80,85.20 273.24,84.09 271.24,83.42"/>
    </edge>
    <edge id=":n31_w1" function="walkingarea">
        <lane id=":n31_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="283.20,91.20 285.20,91.20 291.20,85.20 291.20,83.20 288.76,83.42 286.76,84.09 285.20,85.20 284.09,86.76 283.42,88.76"/>
    </edge>
    <edge id=":n31_w2" function="walkingarea">
        <lane id=":n31_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="287.20,76.80 291.20,76.80 291.20,74.80 268.80,74.80 268.80,76.80 272.80,76.80"/>
    </edge>
    <edge id=":n32_0" function="internal">
        <lane id=":n32_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="278.40,201.20 277.80,197.00 276.00,194.00 273.00,192.20 272.80,192.17"/>
    </edge>
    <edge id=":n32_1" function="internal">
        <lane id=":n32_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="278.40,201.20 278.40,178.80"/>
    </edge>
    <edge id=":n32_2" function="internal">
        <lane id=":n32_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="278.40,201.20 279.11,196.24"/>
    </edge>
    <edge id=":n32_12" function="internal">
        <lane id=":n32_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="272.80,192.17 268.80,191.60"/>
    </edge>
    <edge id=":n32_13" function="internal">
        <lane id=":n32_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="279.11,196.24 279.20,195.60 281.60,191.60 285.60,189.20 291.20,188.40"/>
    </edge>
    <edge id=":n32_3" function="internal">
        <lane id=":n32_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="291.20,191.60 287.00,192.20 284.00,194.00 282.20,197.00 282.17,197.20"/>
    </edge>
    <edge id=":n32_4" function="internal">
        <lane id=":n32_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="291.20,191.60 268.80,191.60"/>
    </edge>
    <edge id=":n32_5" function="internal">
        <lane id=":n32_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="291.20,191.60 286.24,190.89"/>
    </edge>
    <edge id=":n32_14" function="internal">
        <lane id=":n32_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="282.17,197.20 281.60,201.20"/>
    </edge>
    <edge id=":n32_15" function="internal">
        <lane id=":n32_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="286.24,190.89 285.60,190.80 281.60,188.40 279.20,184.40 278.40,178.80"/>
    </edge>
    <edge id=":n32_6" function="internal">
        <lane id=":n32_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="281.60,178.80 282.20,183.00 284.00,186.00 287.00,187.80 287.20,187.83"/>
    </edge>
    <edge id=":n32_7" function="internal">
        <lane id=":n32_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="281.60,178.80 281.60,201.20"/>
    </edge>
    <edge id=":n32_8" function="internal">
        <lane id=":n32_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="281.60,178.80 280.89,183.76"/>
    </edge>
    <edge id=":n32_16" function="internal">
        <lane id=":n32_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="287.20,187.83 291.20,188.40"/>
    </edge>
    <edge id=":n32_17" function="internal">
        <lane id=":n32_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="280.89,183.76 280.80,184.40 278.40,188.40 274.40,190.80 268.80,191.60"/>
    </edge>
    <edge id=":n32_9" function="internal">
        <lane id=":n32_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="268.80,188.40 273.00,187.80 276.00,186.00 277.80,183.00 277.83,182.80"/>
    </edge>
    <edge id=":n32_10" function="internal">
        <lane id=":n32_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="268.80,188.40 291.20,188.40"/>
    </edge>
    <edge id=":n32_11" function="internal">
        <lane id=":n32_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="268.80,188.40 273.76,189.11"/>
    </edge>
    <edge id=":n32_18" function="internal">
        <lane id=":n32_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="277.83,182.80 278.40,178.80"/>
    </edge>
    <edge id=":n32_19" function="internal">
        <lane id=":n32_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="273.76,189.11 274.40,189.20 278.40,191.60 280.80,195.60 281.60,201.20"/>
    </edge>
    <edge id=":n32_c0" function="crossing" crossingEdges="n32ton33 n33ton32">
        <lane id=":n32_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="283.20,199.20 276.80,199.20" outlineShape="283.20,201.20 276.80,201.20 276.58,198.76 276.06,197.20 283.94,197.20 283.42,198.76"/>
    </edge>
    <edge id=":n32_c1" function="crossing" crossingEdges="n32ton42 n42ton32">
        <lane id=":n32_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.20,186.80 289.20,193.20" outlineShape="291.20,186.70 291.20,193.30 288.76,193.42 287.20,193.94 287.20,186.06 288.76,186.58"/>
    </edge>
    <edge id=":n32_c2" function="crossing" crossingEdges="n32ton31 n31ton32">
        <lane id=":n32_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="276.80,180.80 283.20,180.80" outlineShape="276.80,178.80 283.20,178.80 283.42,181.24 283.94,182.80 276.06,182.80 276.58,181.24"/>
    </edge>
    <edge id=":n32_c3" function="crossing" crossingEdges="n32ton22 n22ton32">
        <lane id=":n32_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="270.80,193.20 270.80,186.80" outlineShape="268.80,193.30 268.80,186.70 271.24,186.58 272.80,186.06 272.80,193.94 271.24,193.42"/>
    </edge>
    <edge id=":n32_w0" function="walkingarea">
        <lane id=":n32_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="268.80,193.20 268.80,195.20 274.80,201.20 276.80,201.20 276.58,198.76 275.91,196.76 274.80,195.20 273.24,194.09 271.24,193.42"/>
    </edge>
    <edge id=":n32_w1" function="walkingarea">
        <lane id=":n32_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="283.20,201.20 285.20,201.20 291.20,195.20 291.20,193.20 288.76,193.42 286.76,194.09 285.20,195.20 284.09,196.76 283.42,198.76"/>
    </edge>
    <edge id=":n32_w2" function="walkingarea">
        <lane id=":n32_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="291.20,186.80 291.20,184.80 285.20,178.80 283.20,178.80 283.42,181.24 284.09,183.24 285.20,184.80 286.76,185.91 288.76,186.58"/>
    </edge>
    <edge id=":n32_w3" function="walkingarea">
        <lane id=":n32_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="276.80,178.80 274.80,178.80 268.80,184.80 268.80,186.80 271.24,186.58 273.24,185.91 274.80,184.80 275.91,183.24 276.58,181.24"/>
    </edge>
    <edge id=":n33_0" function="internal">
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="291.20,261.60 268.80,261.60"/>
    </edge>
    <edge id=":n33_1" function="internal">
        <lane id=":n33_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="291.20,261.60 286.24,260.89"/>
    </edge>
    <edge id=":n33_6" function="internal">
        <lane id=":n33_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="286.24,260.89 285.60,260.80 281.60,258.40 279.20,254.40 278.40,248.80"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="281.60,248.80 282.20,253.00 284.00,256.00 287.00,257.80 287.20,257.83"/>
    </edge>
    <edge id=":n33_3" function="internal">
        <lane id=":n33_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="281.60,248.80 280.80,254.40 278.40,258.40 274.40,260.80 272.80,261.03"/>
    </edge>
    <edge id=":n33_7" function="internal">
        <lane id=":n33_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="287.20,257.83 291.20,258.40"/>
    </edge>
    <edge id=":n33_8" function="internal">
        <lane id=":n33_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="272.80,261.03 268.80,261.60"/>
    </edge>
    <edge id=":n33_4" function="internal">
        <lane id=":n33_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="268.80,258.40 273.00,257.80 276.00,256.00 277.80,253.00 277.83,252.80"/>
    </edge>
    <edge id=":n33_5" function="internal">
        <lane id=":n33_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="268.80,258.40 291.20,258.40"/>
    </edge>
    <edge id=":n33_9" function="internal">
        <lane id=":n33_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="277.83,252.80 278.40,248.80"/>
    </edge>
    <edge id=":n33_c0" function="crossing" crossingEdges="n33ton42 n42ton33">
        <lane id=":n33_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.20,256.80 289.20,263.20" outlineShape="291.20,256.80 291.20,263.20 287.20,263.20 287.20,256.06 288.76,256.58"/>
    </edge>
    <edge id=":n33_c1" function="crossing" crossingEdges="n33ton32 n32ton33">
        <lane id=":n33_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="276.80,250.80 283.20,250.80" outlineShape="276.80,248.80 283.20,248.80 283.42,251.24 283.94,252.80 276.06,252.80 276.58,251.24"/>
    </edge>
    <edge id=":n33_c2" function="crossing" crossingEdges="n33ton23 n23ton33">
        <lane id=":n33_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="270.80,263.20 270.80,256.80" outlineShape="268.80,263.20 268.80,256.80 271.24,256.58 272.80,256.06 272.80,263.20"/>
    </edge>
    <edge id=":n33_w0" function="walkingarea">
        <lane id=":n33_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="272.80,263.20 268.80,263.20 268.80,265.20 291.20,265.20 291.20,263.20 287.20,263.20"/>
    </edge>
    <edge id=":n33_w1" function="walkingarea">
        <lane id=":n33_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="291.20,256.80 291.20,254.80 285.20,248.80 283.20,248.80 283.42,251.24 284.09,253.24 285.20,254.80 286.76,255.91 288.76,256.58"/>
    </edge>
    <edge id=":n33_w2" function="walkingarea">
        <lane id=":n33_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="276.80,248.80 274.80,248.80 268.80,254.80 268.80,256.80 271.24,256.58 273.24,255.91 274.80,254.80 275.91,253.24 276.58,251.24"/>
    </edge>
    <edge id=":n41_0" function="internal">
        <lane id=":n41_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="348.40,91.20 347.80,87.00 346.00,84.00 343.00,82.20 342.80,82.17"/>
    </edge>
    <edge id=":n41_1" function="internal">
        <lane id=":n41_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="348.40,91.20 348.40,68.80"/>
    </edge>
    <edge id=":n41_6" function="internal">
        <lane id=":n41_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="342.80,82.17 338.80,81.60"/>
    </edge>
    <edge id=":n41_2" function="internal">
        <lane id=":n41_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="351.60,68.80 351.60,91.20"/>
    </edge>
    <edge id=":n41_3" function="internal">
        <lane id=":n41_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="351.60,68.80 350.89,73.76"/>
    </edge>
    <edge id=":n41_7" function="internal">
        <lane id=":n41_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="350.89,73.76 350.80,74.40 348.40,78.40 344.40,80.80 338.80,81.60"/>
    </edge>
    <edge id=":n41_4" function="internal">
        <lane id=":n41_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="338.80,78.40 343.00,77.80 346.00,76.00 347.80,73.00 347.83,72.80"/>
    </edge>
    <edge id=":n41_5" function="internal">
        <lane id=":n41_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="338.80,78.40 344.40,79.20 348.40,81.60 350.80,85.60 351.03,87.20"/>
    </edge>
    <edge id=":n41_8" function="internal">
        <lane id=":n41_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="347.83,72.80 348.40,68.80"/>
    </edge>
    <edge id=":n41_9" function="internal">
        <lane id=":n41_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="351.03,87.20 351.60,91.20"/>
    </edge>
    <edge id=":n41_c0" function="crossing" crossingEdges="n41ton42 n42ton41">
        <lane id=":n41_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="353.20,89.20 346.80,89.20" outlineShape="353.20,91.20 346.80,91.20 346.58,88.76 346.06,87.20 353.20,87.20"/>
    </edge>
    <edge id=":n41_c1" function="crossing" crossingEdges="n41ton30 n30ton41">
        <lane id=":n41_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="346.80,70.80 353.20,70.80" outlineShape="346.80,68.80 353.20,68.80 353.20,72.80 346.06,72.80 346.58,71.24"/>
    </edge>
    <edge id=":n41_c2" function="crossing" crossingEdges="n41ton31 n31ton41">
        <lane id=":n41_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,83.20 340.80,76.80" outlineShape="338.80,83.30 338.80,76.70 341.24,76.58 342.80,76.06 342.80,83.94 341.24,83.42"/>
    </edge>
    <edge id=":n41_w0" function="walkingarea">
        <lane id=":n41_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="338.80,83.20 338.80,85.20 344.80,91.20 346.80,91.20 346.58,88.76 345.91,86.76 344.80,85.20 343.24,84.09 341.24,83.42"/>
    </edge>
    <edge id=":n41_w1" function="walkingarea">
        <lane id=":n41_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="353.20,87.20 353.20,91.20 355.20,91.20 355.20,68.80 353.20,68.80 353.20,72.80"/>
    </edge>
    <edge id=":n41_w2" function="walkingarea">
        <lane id=":n41_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="346.80,68.80 344.80,68.80 338.80,74.80 338.80,76.80 341.24,76.58 343.24,75.91 344.80,74.80 345.91,73.24 346.58,71.24"/>
    </edge>
    <edge id=":n42_0" function="internal">
        <lane id=":n42_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="348.40,201.20 347.80,197.00 346.00,194.00 343.00,192.20 342.80,192.17"/>
    </edge>
    <edge id=":n42_1" function="internal">
        <lane id=":n42_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="348.40,201.20 348.40,178.80"/>
    </edge>
    <edge id=":n42_6" function="internal">
        <lane id=":n42_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="342.80,192.17 338.80,191.60"/>
    </edge>
    <edge id=":n42_2" function="internal">
        <lane id=":n42_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="351.60,178.80 351.60,201.20"/>
    </edge>
    <edge id=":n42_3" function="internal">
        <lane id=":n42_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="351.60,178.80 350.89,183.76"/>
    </edge>
    <edge id=":n42_7" function="internal">
        <lane id=":n42_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="350.89,183.76 350.80,184.40 348.40,188.40 344.40,190.80 338.80,191.60"/>
    </edge>
    <edge id=":n42_4" function="internal">
        <lane id=":n42_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="338.80,188.40 343.00,187.80 346.00,186.00 347.80,183.00 347.83,182.80"/>
    </edge>
    <edge id=":n42_5" function="internal">
        <lane id=":n42_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="338.80,188.40 344.40,189.20 348.40,191.60 350.80,195.60 351.03,197.20"/>
    </edge>
    <edge id=":n42_8" function="internal">
        <lane id=":n42_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="347.83,182.80 348.40,178.80"/>
    </edge>
    <edge id=":n42_9" function="internal">
        <lane id=":n42_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="351.03,197.20 351.60,201.20"/>
    </edge>
    <edge id=":n42_c0" function="crossing" crossingEdges="n42ton33 n33ton42">
        <lane id=":n42_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="353.20,199.20 346.80,199.20" outlineShape="353.20,201.20 346.80,201.20 346.58,198.76 346.06,197.20 353.20,197.20"/>
    </edge>
    <edge id=":n42_c1" function="crossing" crossingEdges="n42ton41 n41ton42">
        <lane id=":n42_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="346.80,180.80 353.20,180.80" outlineShape="346.80,178.80 353.20,178.80 353.20,182.80 346.06,182.80 346.58,181.24"/>
    </edge>
    <edge id=":n42_c2" function="crossing" crossingEdges="n42ton32 n32ton42">
        <lane id=":n42_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,193.20 340.80,186.80" outlineShape="338.80,193.30 338.80,186.70 341.24,186.58 342.80,186.06 342.80,193.94 341.24,193.42"/>
    </edge>
    <edge id=":n42_w0" function="walkingarea">
        <lane id=":n42_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="338.80,193.20 338.80,195.20 344.80,201.20 346.80,201.20 346.58,198.76 345.91,196.76 344.80,195.20 343.24,194.09 341.24,193.42"/>
    </edge>
    <edge id=":n42_w1" function="walkingarea">
        <lane id=":n42_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="353.20,197.20 353.20,201.20 355.20,201.20 355.20,178.80 353.20,178.80 353.20,182.80"/>
    </edge>
    <edge id=":n42_w2" function="walkingarea">
        <lane id=":n42_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="346.80,178.80 344.80,178.80 338.80,184.80 338.80,186.80 341.24,186.58 343.24,185.91 344.80,184.80 345.91,183.24 346.58,181.24"/>
    </edge>

    <edge id="n01ton02" from="n01" to="n02" priority="-1">
        <lane id="n01ton02_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="4.20,91.20 4.20,178.80"/>
        <lane id="n01ton02_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="1.60,91.20 1.60,178.80"/>
    </edge>
    <edge id="n01ton10" from="n01" to="n10" priority="-1" shape="0.00,80.00 0.00,15.00 0.29,12.07 1.14,9.26 2.53,6.67 4.39,4.39 6.67,2.53 9.26,1.14 12.07,0.29 15.00,0.00 90.00,0.00">
        <lane id="n01ton10_0" index="0" allow="pedestrian" speed="11.11" length="145.69" width="2.00" shape="-4.20,68.80 -4.20,14.79 -3.85,11.25 -2.76,7.64 -0.98,4.33 1.40,1.40 4.33,-0.98 7.64,-2.76 11.25,-3.85 14.79,-4.20 78.80,-4.20"/>
        <lane id="n01ton10_1" index="1" disallow="pedestrian" speed="11.11" length="145.69" shape="-1.60,68.80 -1.60,14.92 -1.29,11.76 -0.35,8.64 1.19,5.78 3.25,3.25 5.78,1.19 8.64,-0.35 11.76,-1.29 14.92,-1.60 78.80,-1.60"/>
    </edge>
    <edge id="n01ton11" from="n01" to="n11" priority="-1">
        <lane id="n01ton11_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="11.20,75.80 78.80,75.80"/>
        <lane id="n01ton11_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="11.20,78.40 78.80,78.40"/>
    </edge>
    <edge id="n02ton01" from="n02" to="n01" priority="-1">
        <lane id="n02ton01_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="-4.20,178.80 -4.20,91.20"/>
        <lane id="n02ton01_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="-1.60,178.80 -1.60,91.20"/>
    </edge>
    <edge id="n02ton12" from="n02" to="n12" priority="-1">
        <lane id="n02ton12_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="11.20,185.80 78.80,185.80"/>
        <lane id="n02ton12_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="11.20,188.40 78.80,188.40"/>
    </edge>
    <edge id="n02ton13" from="n02" to="n13" priority="-1" shape="0.00,190.00 0.00,245.00 0.29,247.93 1.14,250.74 2.53,253.33 4.39,255.61 6.67,257.47 9.26,258.86 12.07,259.71 15.00,260.00 90.00,260.00">
        <lane id="n02ton13_0" index="0" allow="pedestrian" speed="11.11" length="126.56" width="2.00" shape="4.20,201.20 4.20,244.79 4.43,247.11 5.04,249.12 6.04,250.99 7.38,252.62 9.01,253.96 10.88,254.96 12.89,255.57 15.21,255.80 78.80,255.80"/>
        <lane id="n02ton13_1" index="1" disallow="pedestrian" speed="11.11" length="126.56" shape="1.60,201.20 1.60,244.92 1.87,247.62 2.63,250.12 3.87,252.44 5.53,254.47 7.56,256.13 9.88,257.37 12.38,258.13 15.08,258.40 78.80,258.40"/>
    </edge>
    <edge id="n10ton01" from="n10" to="n01" priority="-1" shape="90.00,0.00 15.00,0.00 12.07,0.29 9.26,1.14 6.67,2.53 4.39,4.39 2.53,6.67 1.14,9.26 0.29,12.07 0.00,15.00 0.00,80.00">
        <lane id="n10ton01_0" index="0" allow="pedestrian" speed="11.11" length="136.56" width="2.00" shape="78.80,4.20 15.21,4.20 12.89,4.43 10.88,5.04 9.01,6.04 7.38,7.38 6.04,9.01 5.04,10.88 4.43,12.89 4.20,15.21 4.20,68.80"/>
        <lane id="n10ton01_1" index="1" disallow="pedestrian" speed="11.11" length="136.56" shape="78.80,1.60 15.08,1.60 12.38,1.87 9.88,2.63 7.56,3.87 5.53,5.53 3.87,7.56 2.63,9.88 1.87,12.38 1.60,15.08 1.60,68.80"/>
    </edge>
    <edge id="n10ton11" from="n10" to="n11" priority="-1">
        <lane id="n10ton11_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="94.20,11.20 94.20,68.80"/>
        <lane id="n10ton11_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="91.60,11.20 91.60,68.80"/>
    </edge>
    <edge id="n10ton20" from="n10" to="n20" priority="-1">
        <lane id="n10ton20_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="101.20,-4.20 158.80,-4.20"/>
        <lane id="n10ton20_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="101.20,-1.60 158.80,-1.60"/>
    </edge>
    <edge id="n11ton01" from="n11" to="n01" priority="-1">
        <lane id="n11ton01_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="78.80,84.20 11.20,84.20"/>
        <lane id="n11ton01_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="78.80,81.60 11.20,81.60"/>
    </edge>
    <edge id="n11ton10" from="n11" to="n10" priority="-1">
        <lane id="n11ton10_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="85.80,68.80 85.80,11.20"/>
        <lane id="n11ton10_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="88.40,68.80 88.40,11.20"/>
    </edge>
    <edge id="n11ton12" from="n11" to="n12" priority="-1">
        <lane id="n11ton12_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="94.20,91.20 94.20,178.80"/>
        <lane id="n11ton12_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="91.60,91.20 91.60,178.80"/>
    </edge>
    <edge id="n11ton21" from="n11" to="n21" priority="-1">
        <lane id="n11ton21_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="101.20,75.80 158.80,75.80"/>
        <lane id="n11ton21_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="101.20,78.40 158.80,78.40"/>
    </edge>
    <edge id="n12ton02" from="n12" to="n02" priority="-1">
        <lane id="n12ton02_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="78.80,194.20 11.20,194.20"/>
        <lane id="n12ton02_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="78.80,191.60 11.20,191.60"/>
    </edge>
    <edge id="n12ton11" from="n12" to="n11" priority="-1">
        <lane id="n12ton11_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="85.80,178.80 85.80,91.20"/>
        <lane id="n12ton11_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="88.40,178.80 88.40,91.20"/>
    </edge>
    <edge id="n12ton13" from="n12" to="n13" priority="-1">
        <lane id="n12ton13_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="94.20,201.20 94.20,248.80"/>
        <lane id="n12ton13_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="91.60,201.20 91.60,248.80"/>
    </edge>
    <edge id="n13ton02" from="n13" to="n02" priority="-1" shape="90.00,260.00 15.00,260.00 12.07,259.71 9.26,258.86 6.67,257.47 4.39,255.61 2.53,253.33 1.14,250.74 0.29,247.93 0.00,245.00 0.00,190.00">
        <lane id="n13ton02_0" index="0" allow="pedestrian" speed="11.11" length="135.69" width="2.00" shape="78.80,264.20 14.79,264.20 11.25,263.85 7.64,262.76 4.33,260.98 1.40,258.60 -0.98,255.67 -2.76,252.36 -3.85,248.75 -4.20,245.21 -4.20,201.20"/>
        <lane id="n13ton02_1" index="1" disallow="pedestrian" speed="11.11" length="135.69" shape="78.80,261.60 14.92,261.60 11.76,261.29 8.64,260.35 5.78,258.81 3.25,256.75 1.19,254.22 -0.35,251.36 -1.29,248.24 -1.60,245.08 -1.60,201.20"/>
    </edge>
    <edge id="n13ton12" from="n13" to="n12" priority="-1">
        <lane id="n13ton12_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="85.80,248.80 85.80,201.20"/>
        <lane id="n13ton12_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="88.40,248.80 88.40,201.20"/>
    </edge>
    <edge id="n13ton23" from="n13" to="n23" priority="-1">
        <lane id="n13ton23_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="101.20,255.80 158.80,255.80"/>
        <lane id="n13ton23_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="101.20,258.40 158.80,258.40"/>
    </edge>
    <edge id="n20ton10" from="n20" to="n10" priority="-1">
        <lane id="n20ton10_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="158.80,4.20 101.20,4.20"/>
        <lane id="n20ton10_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="158.80,1.60 101.20,1.60"/>
    </edge>
    <edge id="n20ton21" from="n20" to="n21" priority="-1">
        <lane id="n20ton21_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="174.20,11.20 174.20,68.80"/>
        <lane id="n20ton21_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="171.60,11.20 171.60,68.80"/>
    </edge>
    <edge id="n20ton30" from="n20" to="n30" priority="-1">
        <lane id="n20ton30_0" index="0" allow="pedestrian" speed="11.11" length="96.80" width="2.00" shape="181.20,-4.20 278.00,-4.20"/>
        <lane id="n20ton30_1" index="1" disallow="pedestrian" speed="11.11" length="96.80" shape="181.20,-1.60 278.00,-1.60"/>
    </edge>
    <edge id="n21ton11" from="n21" to="n11" priority="-1">
        <lane id="n21ton11_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="158.80,84.20 101.20,84.20"/>
        <lane id="n21ton11_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="158.80,81.60 101.20,81.60"/>
    </edge>
    <edge id="n21ton20" from="n21" to="n20" priority="-1">
        <lane id="n21ton20_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="165.80,68.80 165.80,11.20"/>
        <lane id="n21ton20_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="168.40,68.80 168.40,11.20"/>
    </edge>
    <edge id="n21ton31" from="n21" to="n31" priority="-1">
        <lane id="n21ton31_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="181.20,75.80 268.80,75.80"/>
        <lane id="n21ton31_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="181.20,78.40 268.80,78.40"/>
    </edge>
    <edge id="n22ton23" from="n22" to="n23" priority="-1">
        <lane id="n22ton23_0" index="0" allow="pedestrian" speed="11.11" length="53.60" width="2.00" shape="174.20,195.20 174.20,248.80"/>
        <lane id="n22ton23_1" index="1" disallow="pedestrian" speed="11.11" length="53.60" shape="171.60,195.20 171.60,248.80"/>
    </edge>
    <edge id="n22ton32" from="n22" to="n32" priority="-1">
        <lane id="n22ton32_0" index="0" allow="pedestrian" speed="11.11" length="93.60" width="2.00" shape="175.20,185.80 268.80,185.80"/>
        <lane id="n22ton32_1" index="1" disallow="pedestrian" speed="11.11" length="93.60" shape="175.20,188.40 268.80,188.40"/>
    </edge>
    <edge id="n23ton13" from="n23" to="n13" priority="-1">
        <lane id="n23ton13_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="158.80,264.20 101.20,264.20"/>
        <lane id="n23ton13_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="158.80,261.60 101.20,261.60"/>
    </edge>
    <edge id="n23ton22" from="n23" to="n22" priority="-1">
        <lane id="n23ton22_0" index="0" allow="pedestrian" speed="11.11" length="53.60" width="2.00" shape="165.80,248.80 165.80,195.20"/>
        <lane id="n23ton22_1" index="1" disallow="pedestrian" speed="11.11" length="53.60" shape="168.40,248.80 168.40,195.20"/>
    </edge>
    <edge id="n23ton33" from="n23" to="n33" priority="-1">
        <lane id="n23ton33_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="181.20,255.80 268.80,255.80"/>
        <lane id="n23ton33_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="181.20,258.40 268.80,258.40"/>
    </edge>
    <edge id="n30ton20" from="n30" to="n20" priority="-1">
        <lane id="n30ton20_0" index="0" allow="pedestrian" speed="11.11" length="96.80" width="2.00" shape="278.00,4.20 181.20,4.20"/>
        <lane id="n30ton20_1" index="1" disallow="pedestrian" speed="11.11" length="96.80" shape="278.00,1.60 181.20,1.60"/>
    </edge>
    <edge id="n30ton41" from="n30" to="n41" priority="-1" shape="280.00,0.00 335.00,0.00 337.93,0.29 340.74,1.14 343.33,2.53 345.61,4.39 347.47,6.67 348.86,9.26 349.71,12.07 350.00,15.00 350.00,80.00">
        <lane id="n30ton41_0" index="0" allow="pedestrian" speed="11.11" length="134.89" width="2.00" shape="282.00,-4.20 335.21,-4.20 338.75,-3.85 342.36,-2.76 345.67,-0.98 348.60,1.40 350.98,4.33 352.76,7.64 353.85,11.25 354.20,14.79 354.20,68.80"/>
        <lane id="n30ton41_1" index="1" disallow="pedestrian" speed="11.11" length="134.89" shape="282.00,-1.60 335.08,-1.60 338.24,-1.29 341.36,-0.35 344.22,1.19 346.75,3.25 348.81,5.78 350.35,8.64 351.29,11.76 351.60,14.92 351.60,68.80"/>
    </edge>
    <edge id="n31ton21" from="n31" to="n21" priority="-1">
        <lane id="n31ton21_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="268.80,84.20 181.20,84.20"/>
        <lane id="n31ton21_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="268.80,81.60 181.20,81.60"/>
    </edge>
    <edge id="n31ton32" from="n31" to="n32" priority="-1">
        <lane id="n31ton32_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="284.20,91.20 284.20,178.80"/>
        <lane id="n31ton32_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="281.60,91.20 281.60,178.80"/>
    </edge>
    <edge id="n31ton41" from="n31" to="n41" priority="-1">
        <lane id="n31ton41_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="291.20,75.80 338.80,75.80"/>
        <lane id="n31ton41_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="291.20,78.40 338.80,78.40"/>
    </edge>
    <edge id="n32ton22" from="n32" to="n22" priority="-1">
        <lane id="n32ton22_0" index="0" allow="pedestrian" speed="11.11" length="93.60" width="2.00" shape="268.80,194.20 175.20,194.20"/>
        <lane id="n32ton22_1" index="1" disallow="pedestrian" speed="11.11" length="93.60" shape="268.80,191.60 175.20,191.60"/>
    </edge>
    <edge id="n32ton31" from="n32" to="n31" priority="-1">
        <lane id="n32ton31_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="275.80,178.80 275.80,91.20"/>
        <lane id="n32ton31_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="278.40,178.80 278.40,91.20"/>
    </edge>
    <edge id="n32ton33" from="n32" to="n33" priority="-1">
        <lane id="n32ton33_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="284.20,201.20 284.20,248.80"/>
        <lane id="n32ton33_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="281.60,201.20 281.60,248.80"/>
    </edge>
    <edge id="n32ton42" from="n32" to="n42" priority="-1">
        <lane id="n32ton42_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="291.20,185.80 338.80,185.80"/>
        <lane id="n32ton42_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="291.20,188.40 338.80,188.40"/>
    </edge>
    <edge id="n33ton23" from="n33" to="n23" priority="-1">
        <lane id="n33ton23_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="268.80,264.20 181.20,264.20"/>
        <lane id="n33ton23_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="268.80,261.60 181.20,261.60"/>
    </edge>
    <edge id="n33ton32" from="n33" to="n32" priority="-1">
        <lane id="n33ton32_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="275.80,248.80 275.80,201.20"/>
        <lane id="n33ton32_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="278.40,248.80 278.40,201.20"/>
    </edge>
    <edge id="n33ton42" from="n33" to="n42" priority="-1" shape="280.00,260.00 335.00,260.00 337.93,259.71 340.74,258.86 343.33,257.47 345.61,255.61 347.47,253.33 348.86,250.74 349.71,247.93 350.00,245.00 350.00,190.00">
        <lane id="n33ton42_0" index="0" allow="pedestrian" speed="11.11" length="106.56" width="2.00" shape="291.20,255.80 334.79,255.80 337.11,255.57 339.12,254.96 340.99,253.96 342.62,252.62 343.96,250.99 344.96,249.12 345.57,247.11 345.80,244.79 345.80,201.20"/>
        <lane id="n33ton42_1" index="1" disallow="pedestrian" speed="11.11" length="106.56" shape="291.20,258.40 334.92,258.40 337.62,258.13 340.12,257.37 342.44,256.13 344.47,254.47 346.13,252.44 347.37,250.12 348.13,247.62 348.40,244.92 348.40,201.20"/>
    </edge>
    <edge id="n41ton30" from="n41" to="n30" priority="-1" shape="350.00,80.00 350.00,15.00 349.71,12.07 348.86,9.26 347.47,6.67 345.61,4.39 343.33,2.53 340.74,1.14 337.93,0.29 335.00,0.00 280.00,0.00">
        <lane id="n41ton30_0" index="0" allow="pedestrian" speed="11.11" length="125.76" width="2.00" shape="345.80,68.80 345.80,15.21 345.57,12.89 344.96,10.88 343.96,9.01 342.62,7.38 340.99,6.04 339.12,5.04 337.11,4.43 334.79,4.20 282.00,4.20"/>
        <lane id="n41ton30_1" index="1" disallow="pedestrian" speed="11.11" length="125.76" shape="348.40,68.80 348.40,15.08 348.13,12.38 347.37,9.88 346.13,7.56 344.47,5.53 342.44,3.87 340.12,2.63 337.62,1.87 334.92,1.60 282.00,1.60"/>
    </edge>
    <edge id="n41ton31" from="n41" to="n31" priority="-1">
        <lane id="n41ton31_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="338.80,84.20 291.20,84.20"/>
        <lane id="n41ton31_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="338.80,81.60 291.20,81.60"/>
    </edge>
    <edge id="n41ton42" from="n41" to="n42" priority="-1">
        <lane id="n41ton42_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="354.20,91.20 354.20,178.80"/>
        <lane id="n41ton42_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="351.60,91.20 351.60,178.80"/>
    </edge>
    <edge id="n42ton32" from="n42" to="n32" priority="-1">
        <lane id="n42ton32_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="338.80,194.20 291.20,194.20"/>
        <lane id="n42ton32_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="338.80,191.60 291.20,191.60"/>
    </edge>
    <edge id="n42ton33" from="n42" to="n33" priority="-1" shape="350.00,190.00 350.00,245.00 349.71,247.93 348.86,250.74 347.47,253.33 345.61,255.61 343.33,257.47 340.74,258.86 337.93,259.71 335.00,260.00 280.00,260.00">
        <lane id="n42ton33_0" index="0" allow="pedestrian" speed="11.11" length="115.69" width="2.00" shape="354.20,201.20 354.20,245.21 353.85,248.75 352.76,252.36 350.98,255.67 348.60,258.60 345.67,260.98 342.36,262.76 338.75,263.85 335.21,264.20 291.20,264.20"/>
        <lane id="n42ton33_1" index="1" disallow="pedestrian" speed="11.11" length="115.69" shape="351.60,201.20 351.60,245.08 351.29,248.24 350.35,251.36 348.81,254.22 346.75,256.75 344.22,258.81 341.36,260.35 338.24,261.29 335.08,261.60 291.20,261.60"/>
    </edge>
    <edge id="n42ton41" from="n42" to="n41" priority="-1">
        <lane id="n42ton41_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="345.80,178.80 345.80,91.20"/>
        <lane id="n42ton41_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="348.40,178.80 348.40,91.20"/>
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
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="n13" type="static" programID="0" offset="0">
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
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n22" type="static" programID="0" offset="0">
        <phase duration="15" state="Grr"/>
        <phase duration="3"  state="yrr"/>
        <phase duration="10" state="rgG"/>
        <phase duration="5"  state="rgr"/>
        <phase duration="3"  state="ryr"/>
    </tlLogic>
    <tlLogic id="n23" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n30" type="static" programID="0" offset="0">
        <phase duration="15" state="GGr"/>
        <phase duration="3"  state="yyr"/>
        <phase duration="5"  state="rrG"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="n31" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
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
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n41" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="n42" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="n01" type="traffic_light" x="0.00" y="80.00" incLanes="n02ton01_0 n02ton01_1 n11ton01_0 n11ton01_1 n10ton01_0 n10ton01_1 :n01_w1_0 :n01_w2_0 :n01_w0_0" intLanes=":n01_0_0 :n01_6_0 :n01_7_0 :n01_8_0 :n01_9_0 :n01_5_0 :n01_c0_0 :n01_c1_0 :n01_c2_0" shape="-5.20,91.20 5.20,91.20 5.87,87.87 6.70,86.70 7.87,85.87 9.37,85.37 11.20,85.20 11.20,74.80 7.87,74.13 6.70,73.30 5.87,72.13 5.37,70.63 5.20,68.80 -5.20,68.80" radius="6.00">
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
    <junction id="n02" type="traffic_light" x="0.00" y="190.00" incLanes="n13ton02_0 n13ton02_1 n12ton02_0 n12ton02_1 n01ton02_0 n01ton02_1 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_6_0 :n02_7_0 :n02_8_0 :n02_9_0 :n02_5_0 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-5.20,201.20 5.20,201.20 5.87,197.87 6.70,196.70 7.87,195.87 9.37,195.37 11.20,195.20 11.20,184.80 7.87,184.13 6.70,183.30 5.87,182.13 5.37,180.63 5.20,178.80 -5.20,178.80" radius="6.00">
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
    <junction id="n10" type="traffic_light" x="90.00" y="0.00" incLanes="n11ton10_0 n11ton10_1 n20ton10_0 n20ton10_1 n01ton10_0 n01ton10_1 :n10_w1_0 :n10_w2_0 :n10_w0_0" intLanes=":n10_6_0 :n10_7_0 :n10_8_0 :n10_3_0 :n10_4_0 :n10_9_0 :n10_c0_0 :n10_c1_0 :n10_c2_0" shape="84.80,11.20 95.20,11.20 95.87,7.87 96.70,6.70 97.87,5.87 99.37,5.37 101.20,5.20 101.20,-5.20 78.80,-5.20 78.80,5.20 82.13,5.87 83.30,6.70 84.13,7.87 84.63,9.37" radius="6.00">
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
    <junction id="n11" type="traffic_light" x="90.00" y="80.00" incLanes="n12ton11_0 n12ton11_1 n21ton11_0 n21ton11_1 n10ton11_0 n10ton11_1 n01ton11_0 n01ton11_1 :n11_w1_0 :n11_w2_0 :n11_w3_0 :n11_w0_0" intLanes=":n11_12_0 :n11_1_0 :n11_13_0 :n11_14_0 :n11_4_0 :n11_15_0 :n11_16_0 :n11_7_0 :n11_17_0 :n11_18_0 :n11_10_0 :n11_19_0 :n11_c0_0 :n11_c1_0 :n11_c2_0 :n11_c3_0" shape="84.80,91.20 95.20,91.20 95.87,87.87 96.70,86.70 97.87,85.87 99.37,85.37 101.20,85.20 101.20,74.80 97.87,74.13 96.70,73.30 95.87,72.13 95.37,70.63 95.20,68.80 84.80,68.80 84.13,72.13 83.30,73.30 82.13,74.13 80.63,74.63 78.80,74.80 78.80,85.20 82.13,85.87 83.30,86.70 84.13,87.87 84.63,89.37" radius="6.00">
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
    <junction id="n12" type="traffic_light" x="90.00" y="190.00" incLanes="n13ton12_0 n13ton12_1 n11ton12_0 n11ton12_1 n02ton12_0 n02ton12_1 :n12_w1_0 :n12_w2_0 :n12_w0_0" intLanes=":n12_6_0 :n12_1_0 :n12_2_0 :n12_7_0 :n12_8_0 :n12_9_0 :n12_c0_0 :n12_c1_0 :n12_c2_0" shape="84.80,201.20 95.20,201.20 95.20,178.80 84.80,178.80 84.13,182.13 83.30,183.30 82.13,184.13 80.63,184.63 78.80,184.80 78.80,195.20 82.13,195.87 83.30,196.70 84.13,197.87 84.63,199.37" radius="6.00">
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
    <junction id="n13" type="traffic_light" x="90.00" y="260.00" incLanes="n23ton13_0 n23ton13_1 n12ton13_0 n12ton13_1 n02ton13_0 n02ton13_1 :n13_w1_0 :n13_w2_0 :n13_w0_0" intLanes=":n13_0_0 :n13_6_0 :n13_7_0 :n13_8_0 :n13_9_0 :n13_5_0 :n13_c0_0 :n13_c1_0 :n13_c2_0" shape="101.20,265.20 101.20,254.80 97.87,254.13 96.70,253.30 95.87,252.13 95.37,250.63 95.20,248.80 84.80,248.80 84.13,252.13 83.30,253.30 82.13,254.13 80.63,254.63 78.80,254.80 78.80,265.20" radius="6.00">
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
    <junction id="n20" type="traffic_light" x="170.00" y="0.00" incLanes="n21ton20_0 n21ton20_1 n30ton20_0 n30ton20_1 n10ton20_0 n10ton20_1 :n20_w1_0 :n20_w2_0 :n20_w0_0" intLanes=":n20_6_0 :n20_7_0 :n20_8_0 :n20_3_0 :n20_4_0 :n20_9_0 :n20_c0_0 :n20_c1_0 :n20_c2_0" shape="164.80,11.20 175.20,11.20 175.87,7.87 176.70,6.70 177.87,5.87 179.37,5.37 181.20,5.20 181.20,-5.20 158.80,-5.20 158.80,5.20 162.13,5.87 163.30,6.70 164.13,7.87 164.63,9.37" radius="6.00">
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
    <junction id="n21" type="traffic_light" x="170.00" y="80.00" incLanes="n31ton21_0 n31ton21_1 n20ton21_0 n20ton21_1 n11ton21_0 n11ton21_1 :n21_w1_0 :n21_w2_0 :n21_w0_0" intLanes=":n21_0_0 :n21_6_0 :n21_7_0 :n21_8_0 :n21_9_0 :n21_5_0 :n21_c0_0 :n21_c1_0 :n21_c2_0" shape="181.20,85.20 181.20,74.80 177.87,74.13 176.70,73.30 175.87,72.13 175.37,70.63 175.20,68.80 164.80,68.80 164.13,72.13 163.30,73.30 162.13,74.13 160.63,74.63 158.80,74.80 158.80,85.20" radius="6.00">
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
    <junction id="n22" type="traffic_light" x="170.00" y="190.00" incLanes="n23ton22_0 n23ton22_1 n32ton22_0 n32ton22_1 :n22_w1_0" intLanes=":n22_0_0 :n22_1_0 :n22_c0_0" shape="164.80,195.20 175.20,195.20 175.20,184.80 172.02,185.09 169.42,185.96 167.40,187.40 165.96,189.42 165.09,192.02" radius="6.00">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="n23" type="traffic_light" x="170.00" y="260.00" incLanes="n33ton23_0 n33ton23_1 n22ton23_0 n22ton23_1 n13ton23_0 n13ton23_1 :n23_w1_0 :n23_w2_0 :n23_w0_0" intLanes=":n23_0_0 :n23_6_0 :n23_7_0 :n23_8_0 :n23_9_0 :n23_5_0 :n23_c0_0 :n23_c1_0 :n23_c2_0" shape="181.20,265.20 181.20,254.80 177.87,254.13 176.70,253.30 175.87,252.13 175.37,250.63 175.20,248.80 164.80,248.80 164.13,252.13 163.30,253.30 162.13,254.13 160.63,254.63 158.80,254.80 158.80,265.20" radius="6.00">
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
    <junction id="n30" type="traffic_light" x="280.00" y="0.00" incLanes="n41ton30_0 n41ton30_1 n20ton30_0 n20ton30_1 :n30_w1_0" intLanes=":n30_0_0 :n30_1_0 :n30_c0_0" shape="282.00,5.20 282.00,-5.20 278.00,-5.20 278.00,5.20" radius="1.50">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="n31" type="traffic_light" x="280.00" y="80.00" incLanes="n32ton31_0 n32ton31_1 n41ton31_0 n41ton31_1 n21ton31_0 n21ton31_1 :n31_w1_0 :n31_w2_0 :n31_w0_0" intLanes=":n31_6_0 :n31_7_0 :n31_8_0 :n31_3_0 :n31_4_0 :n31_9_0 :n31_c0_0 :n31_c1_0 :n31_c2_0" shape="274.80,91.20 285.20,91.20 285.87,87.87 286.70,86.70 287.87,85.87 289.37,85.37 291.20,85.20 291.20,74.80 268.80,74.80 268.80,85.20 272.13,85.87 273.30,86.70 274.13,87.87 274.63,89.37" radius="6.00">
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
    <junction id="n32" type="traffic_light" x="280.00" y="190.00" incLanes="n33ton32_0 n33ton32_1 n42ton32_0 n42ton32_1 n31ton32_0 n31ton32_1 n22ton32_0 n22ton32_1 :n32_w1_0 :n32_w2_0 :n32_w3_0 :n32_w0_0" intLanes=":n32_12_0 :n32_1_0 :n32_13_0 :n32_14_0 :n32_4_0 :n32_15_0 :n32_16_0 :n32_7_0 :n32_17_0 :n32_18_0 :n32_10_0 :n32_19_0 :n32_c0_0 :n32_c1_0 :n32_c2_0 :n32_c3_0" shape="274.80,201.20 285.20,201.20 285.87,197.87 286.70,196.70 287.87,195.87 289.37,195.37 291.20,195.20 291.20,184.80 287.87,184.13 286.70,183.30 285.87,182.13 285.37,180.63 285.20,178.80 274.80,178.80 274.13,182.13 273.30,183.30 272.13,184.13 270.63,184.63 268.80,184.80 268.80,195.20 272.13,195.87 273.30,196.70 274.13,197.87 274.63,199.37" radius="6.00">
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
    <junction id="n33" type="traffic_light" x="280.00" y="260.00" incLanes="n42ton33_0 n42ton33_1 n32ton33_0 n32ton33_1 n23ton33_0 n23ton33_1 :n33_w1_0 :n33_w2_0 :n33_w0_0" intLanes=":n33_0_0 :n33_6_0 :n33_7_0 :n33_8_0 :n33_9_0 :n33_5_0 :n33_c0_0 :n33_c1_0 :n33_c2_0" shape="291.20,265.20 291.20,254.80 287.87,254.13 286.70,253.30 285.87,252.13 285.37,250.63 285.20,248.80 274.80,248.80 274.13,252.13 273.30,253.30 272.13,254.13 270.63,254.63 268.80,254.80 268.80,265.20" radius="6.00">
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
    <junction id="n41" type="traffic_light" x="350.00" y="80.00" incLanes="n42ton41_0 n42ton41_1 n30ton41_0 n30ton41_1 n31ton41_0 n31ton41_1 :n41_w1_0 :n41_w2_0 :n41_w0_0" intLanes=":n41_6_0 :n41_1_0 :n41_2_0 :n41_7_0 :n41_8_0 :n41_9_0 :n41_c0_0 :n41_c1_0 :n41_c2_0" shape="344.80,91.20 355.20,91.20 355.20,68.80 344.80,68.80 344.13,72.13 343.30,73.30 342.13,74.13 340.63,74.63 338.80,74.80 338.80,85.20 342.13,85.87 343.30,86.70 344.13,87.87 344.63,89.37" radius="6.00">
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
    <junction id="n42" type="traffic_light" x="350.00" y="190.00" incLanes="n33ton42_0 n33ton42_1 n41ton42_0 n41ton42_1 n32ton42_0 n32ton42_1 :n42_w1_0 :n42_w2_0 :n42_w0_0" intLanes=":n42_6_0 :n42_1_0 :n42_2_0 :n42_7_0 :n42_8_0 :n42_9_0 :n42_c0_0 :n42_c1_0 :n42_c2_0" shape="344.80,201.20 355.20,201.20 355.20,178.80 344.80,178.80 344.13,182.13 343.30,183.30 342.13,184.13 340.63,184.63 338.80,184.80 338.80,195.20 342.13,195.87 343.30,196.70 344.13,197.87 344.63,199.37" radius="6.00">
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

    <junction id=":n01_6_0" type="internal" x="-0.89" y="86.24" incLanes=":n01_1_0 n10ton01_1" intLanes=":n01_3_0 :n01_4_0 :n01_5_0 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_7_0" type="internal" x="2.17" y="87.20" incLanes=":n01_2_0" intLanes=":n01_5_0 :n01_c0_0 :n01_c1_0"/>
    <junction id=":n01_8_0" type="internal" x="-1.03" y="72.80" incLanes=":n01_3_0" intLanes=":n01_0_0 :n01_1_0 :n01_5_0 :n01_c1_0 :n01_c2_0"/>
    <junction id=":n01_9_0" type="internal" x="7.20" y="77.83" incLanes=":n01_4_0" intLanes=":n01_1_0 :n01_c1_0 :n01_c2_0"/>
    <junction id=":n02_6_0" type="internal" x="-0.89" y="196.24" incLanes=":n02_1_0 n01ton02_1" intLanes=":n02_3_0 :n02_4_0 :n02_5_0 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_7_0" type="internal" x="2.17" y="197.20" incLanes=":n02_2_0" intLanes=":n02_5_0 :n02_c0_0 :n02_c1_0"/>
    <junction id=":n02_8_0" type="internal" x="-1.03" y="182.80" incLanes=":n02_3_0" intLanes=":n02_0_0 :n02_1_0 :n02_5_0 :n02_c1_0 :n02_c2_0"/>
    <junction id=":n02_9_0" type="internal" x="7.20" y="187.83" incLanes=":n02_4_0" intLanes=":n02_1_0 :n02_c1_0 :n02_c2_0"/>
    <junction id=":n10_6_0" type="internal" x="82.80" y="2.17" incLanes=":n10_0_0" intLanes=":n10_3_0 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n10_7_0" type="internal" x="97.20" y="-1.03" incLanes=":n10_1_0" intLanes=":n10_3_0 :n10_4_0 :n10_5_0 :n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_8_0" type="internal" x="92.17" y="7.20" incLanes=":n10_2_0" intLanes=":n10_5_0 :n10_c0_0 :n10_c1_0"/>
    <junction id=":n10_9_0" type="internal" x="83.76" y="-0.89" incLanes=":n10_5_0 n20ton10_1" intLanes=":n10_1_0 :n10_2_0 :n10_3_0 :n10_c0_0 :n10_c2_0"/>
    <junction id=":n11_12_0" type="internal" x="82.80" y="82.17" incLanes=":n11_0_0" intLanes=":n11_4_0 :n11_8_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n11_13_0" type="internal" x="89.11" y="86.24" incLanes=":n11_2_0 n10ton11_1" intLanes=":n11_4_0 :n11_5_0 :n11_6_0 :n11_7_0 :n11_10_0 :n11_11_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_14_0" type="internal" x="92.17" y="87.20" incLanes=":n11_3_0" intLanes=":n11_7_0 :n11_11_0 :n11_c0_0 :n11_c1_0"/>
    <junction id=":n11_15_0" type="internal" x="96.24" y="80.89" incLanes=":n11_5_0 n01ton11_1" intLanes=":n11_1_0 :n11_2_0 :n11_7_0 :n11_8_0 :n11_9_0 :n11_10_0 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_16_0" type="internal" x="97.20" y="77.83" incLanes=":n11_6_0" intLanes=":n11_2_0 :n11_10_0 :n11_c1_0 :n11_c2_0"/>
    <junction id=":n11_17_0" type="internal" x="90.89" y="73.76" incLanes=":n11_8_0 n12ton11_1" intLanes=":n11_0_0 :n11_1_0 :n11_4_0 :n11_5_0 :n11_10_0 :n11_11_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_18_0" type="internal" x="87.83" y="72.80" incLanes=":n11_9_0" intLanes=":n11_1_0 :n11_5_0 :n11_c2_0 :n11_c3_0"/>
    <junction id=":n11_19_0" type="internal" x="83.76" y="79.11" incLanes=":n11_11_0 n21ton11_1" intLanes=":n11_1_0 :n11_2_0 :n11_3_0 :n11_4_0 :n11_7_0 :n11_8_0 :n11_c0_0 :n11_c3_0"/>
    <junction id=":n12_6_0" type="internal" x="82.80" y="192.17" incLanes=":n12_0_0" intLanes=":n12_3_0 :n12_c0_0 :n12_c2_0"/>
    <junction id=":n12_7_0" type="internal" x="90.89" y="183.76" incLanes=":n12_3_0 n13ton12_1" intLanes=":n12_0_0 :n12_1_0 :n12_5_0 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_8_0" type="internal" x="87.83" y="182.80" incLanes=":n12_4_0" intLanes=":n12_1_0 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_9_0" type="internal" x="91.03" y="197.20" incLanes=":n12_5_0" intLanes=":n12_1_0 :n12_2_0 :n12_3_0 :n12_c0_0 :n12_c2_0"/>
    <junction id=":n13_6_0" type="internal" x="96.24" y="260.89" incLanes=":n13_1_0 n02ton13_1" intLanes=":n13_3_0 :n13_4_0 :n13_5_0 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_7_0" type="internal" x="97.20" y="257.83" incLanes=":n13_2_0" intLanes=":n13_5_0 :n13_c0_0 :n13_c1_0"/>
    <junction id=":n13_8_0" type="internal" x="82.80" y="261.03" incLanes=":n13_3_0" intLanes=":n13_0_0 :n13_1_0 :n13_5_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n13_9_0" type="internal" x="87.83" y="252.80" incLanes=":n13_4_0" intLanes=":n13_1_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n20_6_0" type="internal" x="162.80" y="2.17" incLanes=":n20_0_0" intLanes=":n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n20_7_0" type="internal" x="177.20" y="-1.03" incLanes=":n20_1_0" intLanes=":n20_3_0 :n20_4_0 :n20_5_0 :n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_8_0" type="internal" x="172.17" y="7.20" incLanes=":n20_2_0" intLanes=":n20_5_0 :n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_9_0" type="internal" x="163.76" y="-0.89" incLanes=":n20_5_0 n30ton20_1" intLanes=":n20_1_0 :n20_2_0 :n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_6_0" type="internal" x="176.24" y="80.89" incLanes=":n21_1_0 n11ton21_1" intLanes=":n21_3_0 :n21_4_0 :n21_5_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_7_0" type="internal" x="177.20" y="77.83" incLanes=":n21_2_0" intLanes=":n21_5_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_8_0" type="internal" x="162.80" y="81.03" incLanes=":n21_3_0" intLanes=":n21_0_0 :n21_1_0 :n21_5_0 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_9_0" type="internal" x="167.83" y="72.80" incLanes=":n21_4_0" intLanes=":n21_1_0 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n23_6_0" type="internal" x="176.24" y="260.89" incLanes=":n23_1_0 n13ton23_1" intLanes=":n23_3_0 :n23_4_0 :n23_5_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_7_0" type="internal" x="177.20" y="257.83" incLanes=":n23_2_0" intLanes=":n23_5_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_8_0" type="internal" x="162.80" y="261.03" incLanes=":n23_3_0" intLanes=":n23_0_0 :n23_1_0 :n23_5_0 :n23_c1_0 :n23_c2_0"/>
    <junction id=":n23_9_0" type="internal" x="167.83" y="252.80" incLanes=":n23_4_0" intLanes=":n23_1_0 :n23_c1_0 :n23_c2_0"/>
    <junction id=":n31_6_0" type="internal" x="272.80" y="82.17" incLanes=":n31_0_0" intLanes=":n31_3_0 :n31_c0_0 :n31_c2_0"/>
    <junction id=":n31_7_0" type="internal" x="287.20" y="78.97" incLanes=":n31_1_0" intLanes=":n31_3_0 :n31_4_0 :n31_5_0 :n31_c0_0 :n31_c1_0"/>
    <junction id=":n31_8_0" type="internal" x="282.17" y="87.20" incLanes=":n31_2_0" intLanes=":n31_5_0 :n31_c0_0 :n31_c1_0"/>
    <junction id=":n31_9_0" type="internal" x="273.76" y="79.11" incLanes=":n31_5_0 n41ton31_1" intLanes=":n31_1_0 :n31_2_0 :n31_3_0 :n31_c0_0 :n31_c2_0"/>
    <junction id=":n32_12_0" type="internal" x="272.80" y="192.17" incLanes=":n32_0_0" intLanes=":n32_4_0 :n32_8_0 :n32_c0_0 :n32_c3_0"/>
    <junction id=":n32_13_0" type="internal" x="279.11" y="196.24" incLanes=":n32_2_0 n31ton32_1" intLanes=":n32_4_0 :n32_5_0 :n32_6_0 :n32_7_0 :n32_10_0 :n32_11_0 :n32_c0_0 :n32_c1_0"/>
    <junction id=":n32_14_0" type="internal" x="282.17" y="197.20" incLanes=":n32_3_0" intLanes=":n32_7_0 :n32_11_0 :n32_c0_0 :n32_c1_0"/>
    <junction id=":n32_15_0" type="internal" x="286.24" y="190.89" incLanes=":n32_5_0 n22ton32_1" intLanes=":n32_1_0 :n32_2_0 :n32_7_0 :n32_8_0 :n32_9_0 :n32_10_0 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_16_0" type="internal" x="287.20" y="187.83" incLanes=":n32_6_0" intLanes=":n32_2_0 :n32_10_0 :n32_c1_0 :n32_c2_0"/>
    <junction id=":n32_17_0" type="internal" x="280.89" y="183.76" incLanes=":n32_8_0 n33ton32_1" intLanes=":n32_0_0 :n32_1_0 :n32_4_0 :n32_5_0 :n32_10_0 :n32_11_0 :n32_c2_0 :n32_c3_0"/>
    <junction id=":n32_18_0" type="internal" x="277.83" y="182.80" incLanes=":n32_9_0" intLanes=":n32_1_0 :n32_5_0 :n32_c2_0 :n32_c3_0"/>
    <junction id=":n32_19_0" type="internal" x="273.76" y="189.11" incLanes=":n32_11_0 n42ton32_1" intLanes=":n32_1_0 :n32_2_0 :n32_3_0 :n32_4_0 :n32_7_0 :n32_8_0 :n32_c0_0 :n32_c3_0"/>
    <junction id=":n33_6_0" type="internal" x="286.24" y="260.89" incLanes=":n33_1_0 n23ton33_1" intLanes=":n33_3_0 :n33_4_0 :n33_5_0 :n33_c0_0 :n33_c1_0"/>
    <junction id=":n33_7_0" type="internal" x="287.20" y="257.83" incLanes=":n33_2_0" intLanes=":n33_5_0 :n33_c0_0 :n33_c1_0"/>
    <junction id=":n33_8_0" type="internal" x="272.80" y="261.03" incLanes=":n33_3_0" intLanes=":n33_0_0 :n33_1_0 :n33_5_0 :n33_c1_0 :n33_c2_0"/>
    <junction id=":n33_9_0" type="internal" x="277.83" y="252.80" incLanes=":n33_4_0" intLanes=":n33_1_0 :n33_c1_0 :n33_c2_0"/>
    <junction id=":n41_6_0" type="internal" x="342.80" y="82.17" incLanes=":n41_0_0" intLanes=":n41_3_0 :n41_c0_0 :n41_c2_0"/>
    <junction id=":n41_7_0" type="internal" x="350.89" y="73.76" incLanes=":n41_3_0 n42ton41_1" intLanes=":n41_0_0 :n41_1_0 :n41_5_0 :n41_c1_0 :n41_c2_0"/>
    <junction id=":n41_8_0" type="internal" x="347.83" y="72.80" incLanes=":n41_4_0" intLanes=":n41_1_0 :n41_c1_0 :n41_c2_0"/>
    <junction id=":n41_9_0" type="internal" x="351.03" y="87.20" incLanes=":n41_5_0" intLanes=":n41_1_0 :n41_2_0 :n41_3_0 :n41_c0_0 :n41_c2_0"/>
    <junction id=":n42_6_0" type="internal" x="342.80" y="192.17" incLanes=":n42_0_0" intLanes=":n42_3_0 :n42_c0_0 :n42_c2_0"/>
    <junction id=":n42_7_0" type="internal" x="350.89" y="183.76" incLanes=":n42_3_0 n33ton42_1" intLanes=":n42_0_0 :n42_1_0 :n42_5_0 :n42_c1_0 :n42_c2_0"/>
    <junction id=":n42_8_0" type="internal" x="347.83" y="182.80" incLanes=":n42_4_0" intLanes=":n42_1_0 :n42_c1_0 :n42_c2_0"/>
    <junction id=":n42_9_0" type="internal" x="351.03" y="197.20" incLanes=":n42_5_0" intLanes=":n42_1_0 :n42_2_0 :n42_3_0 :n42_c0_0 :n42_c2_0"/>

    <connection from="n01ton02" to="n02ton12" fromLane="1" toLane="1" via=":n02_4_0" tl="n02" linkIndex="4" dir="r" state="o"/>
    <connection from="n01ton02" to="n02ton13" fromLane="1" toLane="1" via=":n02_5_0" tl="n02" linkIndex="5" dir="s" state="o"/>
    <connection from="n01ton10" to="n10ton20" fromLane="1" toLane="1" via=":n10_4_0" tl="n10" linkIndex="4" dir="s" state="o"/>
    <connection from="n01ton10" to="n10ton11" fromLane="1" toLane="1" via=":n10_5_0" tl="n10" linkIndex="5" dir="l" state="o"/>
    <connection from="n01ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_9_0" tl="n11" linkIndex="9" dir="r" state="o"/>
    <connection from="n01ton11" to="n11ton21" fromLane="1" toLane="1" via=":n11_10_0" tl="n11" linkIndex="10" dir="s" state="o"/>
    <connection from="n01ton11" to="n11ton12" fromLane="1" toLane="1" via=":n11_11_0" tl="n11" linkIndex="11" dir="l" state="o"/>
    <connection from="n02ton01" to="n01ton10" fromLane="1" toLane="1" via=":n01_0_0" tl="n01" linkIndex="0" dir="s" state="o"/>
    <connection from="n02ton01" to="n01ton11" fromLane="1" toLane="1" via=":n01_1_0" tl="n01" linkIndex="1" dir="l" state="o"/>
    <connection from="n02ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_4_0" tl="n12" linkIndex="4" dir="r" state="o"/>
    <connection from="n02ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_5_0" tl="n12" linkIndex="5" dir="l" state="o"/>
    <connection from="n02ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_4_0" tl="n13" linkIndex="4" dir="r" state="o"/>
    <connection from="n02ton13" to="n13ton23" fromLane="1" toLane="1" via=":n13_5_0" tl="n13" linkIndex="5" dir="s" state="o"/>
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
    <connection from="n11ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_2_0" tl="n12" linkIndex="2" dir="s" state="o"/>
    <connection from="n11ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_3_0" tl="n12" linkIndex="3" dir="l" state="o"/>
    <connection from="n11ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="n11ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_5_0" tl="n21" linkIndex="5" dir="s" state="o"/>
    <connection from="n12ton02" to="n02ton13" fromLane="1" toLane="1" via=":n02_2_0" tl="n02" linkIndex="2" dir="r" state="o"/>
    <connection from="n12ton02" to="n02ton01" fromLane="1" toLane="1" via=":n02_3_0" tl="n02" linkIndex="3" dir="l" state="o"/>
    <connection from="n12ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="o"/>
    <connection from="n12ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="o"/>
    <connection from="n12ton11" to="n11ton21" fromLane="1" toLane="1" via=":n11_2_0" tl="n11" linkIndex="2" dir="l" state="o"/>
    <connection from="n12ton13" to="n13ton23" fromLane="1" toLane="1" via=":n13_2_0" tl="n13" linkIndex="2" dir="r" state="o"/>
    <connection from="n12ton13" to="n13ton02" fromLane="1" toLane="1" via=":n13_3_0" tl="n13" linkIndex="3" dir="l" state="o"/>
    <connection from="n13ton02" to="n02ton01" fromLane="1" toLane="1" via=":n02_0_0" tl="n02" linkIndex="0" dir="s" state="o"/>
    <connection from="n13ton02" to="n02ton12" fromLane="1" toLane="1" via=":n02_1_0" tl="n02" linkIndex="1" dir="l" state="o"/>
    <connection from="n13ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_0_0" tl="n12" linkIndex="0" dir="r" state="o"/>
    <connection from="n13ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_1_0" tl="n12" linkIndex="1" dir="s" state="o"/>
    <connection from="n13ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_4_0" tl="n23" linkIndex="4" dir="r" state="o"/>
    <connection from="n13ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_5_0" tl="n23" linkIndex="5" dir="s" state="o"/>
    <connection from="n20ton10" to="n10ton11" fromLane="1" toLane="1" via=":n10_2_0" tl="n10" linkIndex="2" dir="r" state="o"/>
    <connection from="n20ton10" to="n10ton01" fromLane="1" toLane="1" via=":n10_3_0" tl="n10" linkIndex="3" dir="s" state="o"/>
    <connection from="n20ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_2_0" tl="n21" linkIndex="2" dir="r" state="o"/>
    <connection from="n20ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="n20ton30" to="n30ton41" fromLane="1" toLane="1" via=":n30_1_0" tl="n30" linkIndex="1" dir="s" state="o"/>
    <connection from="n21ton11" to="n11ton12" fromLane="1" toLane="1" via=":n11_3_0" tl="n11" linkIndex="3" dir="r" state="o"/>
    <connection from="n21ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_4_0" tl="n11" linkIndex="4" dir="s" state="o"/>
    <connection from="n21ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_5_0" tl="n11" linkIndex="5" dir="l" state="o"/>
    <connection from="n21ton20" to="n20ton10" fromLane="1" toLane="1" via=":n20_0_0" tl="n20" linkIndex="0" dir="r" state="o"/>
    <connection from="n21ton20" to="n20ton30" fromLane="1" toLane="1" via=":n20_1_0" tl="n20" linkIndex="1" dir="l" state="o"/>
    <connection from="n21ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_4_0" tl="n31" linkIndex="4" dir="s" state="o"/>
    <connection from="n21ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_5_0" tl="n31" linkIndex="5" dir="l" state="o"/>
    <connection from="n22ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_2_0" tl="n23" linkIndex="2" dir="r" state="o"/>
    <connection from="n22ton23" to="n23ton13" fromLane="1" toLane="1" via=":n23_3_0" tl="n23" linkIndex="3" dir="l" state="o"/>
    <connection from="n22ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_9_0" tl="n32" linkIndex="9" dir="r" state="o"/>
    <connection from="n22ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_10_0" tl="n32" linkIndex="10" dir="s" state="o"/>
    <connection from="n22ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_11_0" tl="n32" linkIndex="11" dir="l" state="o"/>
    <connection from="n23ton13" to="n13ton02" fromLane="1" toLane="1" via=":n13_0_0" tl="n13" linkIndex="0" dir="s" state="o"/>
    <connection from="n23ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_1_0" tl="n13" linkIndex="1" dir="l" state="o"/>
    <connection from="n23ton22" to="n22ton32" fromLane="1" toLane="1" via=":n22_0_0" tl="n22" linkIndex="0" dir="l" state="o"/>
    <connection from="n23ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_4_0" tl="n33" linkIndex="4" dir="r" state="o"/>
    <connection from="n23ton33" to="n33ton42" fromLane="1" toLane="1" via=":n33_5_0" tl="n33" linkIndex="5" dir="s" state="o"/>
    <connection from="n30ton20" to="n20ton21" fromLane="1" toLane="1" via=":n20_2_0" tl="n20" linkIndex="2" dir="r" state="o"/>
    <connection from="n30ton20" to="n20ton10" fromLane="1" toLane="1" via=":n20_3_0" tl="n20" linkIndex="3" dir="s" state="o"/>
    <connection from="n30ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_2_0" tl="n41" linkIndex="2" dir="s" state="o"/>
    <connection from="n30ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_3_0" tl="n41" linkIndex="3" dir="l" state="o"/>
    <connection from="n31ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_0_0" tl="n21" linkIndex="0" dir="s" state="o"/>
    <connection from="n31ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_1_0" tl="n21" linkIndex="1" dir="l" state="o"/>
    <connection from="n31ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_6_0" tl="n32" linkIndex="6" dir="r" state="o"/>
    <connection from="n31ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_7_0" tl="n32" linkIndex="7" dir="s" state="o"/>
    <connection from="n31ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_8_0" tl="n32" linkIndex="8" dir="l" state="o"/>
    <connection from="n31ton41" to="n41ton30" fromLane="1" toLane="1" via=":n41_4_0" tl="n41" linkIndex="4" dir="r" state="o"/>
    <connection from="n31ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_5_0" tl="n41" linkIndex="5" dir="l" state="o"/>
    <connection from="n32ton22" to="n22ton23" fromLane="1" toLane="1" via=":n22_1_0" tl="n22" linkIndex="1" dir="r" state="o"/>
    <connection from="n32ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_0_0" tl="n31" linkIndex="0" dir="r" state="o"/>
    <connection from="n32ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_1_0" tl="n31" linkIndex="1" dir="l" state="o"/>
    <connection from="n32ton33" to="n33ton42" fromLane="1" toLane="1" via=":n33_2_0" tl="n33" linkIndex="2" dir="r" state="o"/>
    <connection from="n32ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_3_0" tl="n33" linkIndex="3" dir="l" state="o"/>
    <connection from="n32ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_4_0" tl="n42" linkIndex="4" dir="r" state="o"/>
    <connection from="n32ton42" to="n42ton33" fromLane="1" toLane="1" via=":n42_5_0" tl="n42" linkIndex="5" dir="l" state="o"/>
    <connection from="n33ton23" to="n23ton13" fromLane="1" toLane="1" via=":n23_0_0" tl="n23" linkIndex="0" dir="s" state="o"/>
    <connection from="n33ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_1_0" tl="n23" linkIndex="1" dir="l" state="o"/>
    <connection from="n33ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_0_0" tl="n32" linkIndex="0" dir="r" state="o"/>
    <connection from="n33ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_1_0" tl="n32" linkIndex="1" dir="s" state="o"/>
    <connection from="n33ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_2_0" tl="n32" linkIndex="2" dir="l" state="o"/>
    <connection from="n33ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_0_0" tl="n42" linkIndex="0" dir="r" state="o"/>
    <connection from="n33ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_1_0" tl="n42" linkIndex="1" dir="s" state="o"/>
    <connection from="n41ton30" to="n30ton20" fromLane="1" toLane="1" via=":n30_0_0" tl="n30" linkIndex="0" dir="s" state="o"/>
    <connection from="n41ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_2_0" tl="n31" linkIndex="2" dir="r" state="o"/>
    <connection from="n41ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_3_0" tl="n31" linkIndex="3" dir="s" state="o"/>
    <connection from="n41ton42" to="n42ton33" fromLane="1" toLane="1" via=":n42_2_0" tl="n42" linkIndex="2" dir="s" state="o"/>
    <connection from="n41ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_3_0" tl="n42" linkIndex="3" dir="l" state="o"/>
    <connection from="n42ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_3_0" tl="n32" linkIndex="3" dir="r" state="o"/>
    <connection from="n42ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_4_0" tl="n32" linkIndex="4" dir="s" state="o"/>
    <connection from="n42ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_5_0" tl="n32" linkIndex="5" dir="l" state="o"/>
    <connection from="n42ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_0_0" tl="n33" linkIndex="0" dir="s" state="o"/>
    <connection from="n42ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_1_0" tl="n33" linkIndex="1" dir="l" state="o"/>
    <connection from="n42ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_0_0" tl="n41" linkIndex="0" dir="r" state="o"/>
    <connection from="n42ton41" to="n41ton30" fromLane="1" toLane="1" via=":n41_1_0" tl="n41" linkIndex="1" dir="s" state="o"/>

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
    <connection from=":n02_2" to="n02ton13" fromLane="0" toLane="1" via=":n02_7_0" dir="r" state="m"/>
    <connection from=":n02_7" to="n02ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_3" to="n02ton01" fromLane="0" toLane="1" via=":n02_8_0" dir="l" state="m"/>
    <connection from=":n02_8" to="n02ton01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n02_4" to="n02ton12" fromLane="0" toLane="1" via=":n02_9_0" dir="r" state="m"/>
    <connection from=":n02_9" to="n02ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n02_5" to="n02ton13" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n12_0" to="n12ton02" fromLane="0" toLane="1" via=":n12_6_0" dir="r" state="m"/>
    <connection from=":n12_6" to="n12ton02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_1" to="n12ton11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_2" to="n12ton13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n12_3" to="n12ton02" fromLane="0" toLane="1" via=":n12_7_0" dir="l" state="m"/>
    <connection from=":n12_7" to="n12ton02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n12_4" to="n12ton11" fromLane="0" toLane="1" via=":n12_8_0" dir="r" state="m"/>
    <connection from=":n12_8" to="n12ton11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n12_5" to="n12ton13" fromLane="0" toLane="1" via=":n12_9_0" dir="l" state="m"/>
    <connection from=":n12_9" to="n12ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_0" to="n13ton02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_1" to="n13ton12" fromLane="0" toLane="1" via=":n13_6_0" dir="l" state="m"/>
    <connection from=":n13_6" to="n13ton12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_2" to="n13ton23" fromLane="0" toLane="1" via=":n13_7_0" dir="r" state="m"/>
    <connection from=":n13_7" to="n13ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_3" to="n13ton02" fromLane="0" toLane="1" via=":n13_8_0" dir="l" state="m"/>
    <connection from=":n13_8" to="n13ton02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_4" to="n13ton12" fromLane="0" toLane="1" via=":n13_9_0" dir="r" state="m"/>
    <connection from=":n13_9" to="n13ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_5" to="n13ton23" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n21_0" to="n21ton11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n21_1" to="n21ton20" fromLane="0" toLane="1" via=":n21_6_0" dir="l" state="m"/>
    <connection from=":n21_6" to="n21ton20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n21_2" to="n21ton31" fromLane="0" toLane="1" via=":n21_7_0" dir="r" state="m"/>
    <connection from=":n21_7" to="n21ton31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_3" to="n21ton11" fromLane="0" toLane="1" via=":n21_8_0" dir="l" state="m"/>
    <connection from=":n21_8" to="n21ton11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n21_4" to="n21ton20" fromLane="0" toLane="1" via=":n21_9_0" dir="r" state="m"/>
    <connection from=":n21_9" to="n21ton20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n21_5" to="n21ton31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_0" to="n22ton32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n22_1" to="n22ton23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n23_0" to="n23ton13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_1" to="n23ton22" fromLane="0" toLane="1" via=":n23_6_0" dir="l" state="m"/>
    <connection from=":n23_6" to="n23ton22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_2" to="n23ton33" fromLane="0" toLane="1" via=":n23_7_0" dir="r" state="m"/>
    <connection from=":n23_7" to="n23ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_3" to="n23ton13" fromLane="0" toLane="1" via=":n23_8_0" dir="l" state="m"/>
    <connection from=":n23_8" to="n23ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_4" to="n23ton22" fromLane="0" toLane="1" via=":n23_9_0" dir="r" state="m"/>
    <connection from=":n23_9" to="n23ton22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_5" to="n23ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_0" to="n30ton20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_1" to="n30ton41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_0" to="n31ton21" fromLane="0" toLane="1" via=":n31_6_0" dir="r" state="m"/>
    <connection from=":n31_6" to="n31ton21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_1" to="n31ton41" fromLane="0" toLane="1" via=":n31_7_0" dir="l" state="m"/>
    <connection from=":n31_7" to="n31ton41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n31_2" to="n31ton32" fromLane="0" toLane="1" via=":n31_8_0" dir="r" state="m"/>
    <connection from=":n31_8" to="n31ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n31_3" to="n31ton21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_4" to="n31ton41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n31_5" to="n31ton32" fromLane="0" toLane="1" via=":n31_9_0" dir="l" state="m"/>
    <connection from=":n31_9" to="n31ton32" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":n33_0" to="n33ton23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n33_1" to="n33ton32" fromLane="0" toLane="1" via=":n33_6_0" dir="l" state="m"/>
    <connection from=":n33_6" to="n33ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n33_2" to="n33ton42" fromLane="0" toLane="1" via=":n33_7_0" dir="r" state="m"/>
    <connection from=":n33_7" to="n33ton42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n33_3" to="n33ton23" fromLane="0" toLane="1" via=":n33_8_0" dir="l" state="m"/>
    <connection from=":n33_8" to="n33ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n33_4" to="n33ton32" fromLane="0" toLane="1" via=":n33_9_0" dir="r" state="m"/>
    <connection from=":n33_9" to="n33ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n33_5" to="n33ton42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_0" to="n41ton31" fromLane="0" toLane="1" via=":n41_6_0" dir="r" state="m"/>
    <connection from=":n41_6" to="n41ton31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n41_1" to="n41ton30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_2" to="n41ton42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n41_3" to="n41ton31" fromLane="0" toLane="1" via=":n41_7_0" dir="l" state="m"/>
    <connection from=":n41_7" to="n41ton31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n41_4" to="n41ton30" fromLane="0" toLane="1" via=":n41_8_0" dir="r" state="m"/>
    <connection from=":n41_8" to="n41ton30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n41_5" to="n41ton42" fromLane="0" toLane="1" via=":n41_9_0" dir="l" state="m"/>
    <connection from=":n41_9" to="n41ton42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_0" to="n42ton32" fromLane="0" toLane="1" via=":n42_6_0" dir="r" state="m"/>
    <connection from=":n42_6" to="n42ton32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_1" to="n42ton41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_2" to="n42ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_3" to="n42ton32" fromLane="0" toLane="1" via=":n42_7_0" dir="l" state="m"/>
    <connection from=":n42_7" to="n42ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_4" to="n42ton41" fromLane="0" toLane="1" via=":n42_8_0" dir="r" state="m"/>
    <connection from=":n42_8" to="n42ton41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_5" to="n42ton33" fromLane="0" toLane="1" via=":n42_9_0" dir="l" state="m"/>
    <connection from=":n42_9" to="n42ton33" fromLane="0" toLane="1" dir="l" state="m"/>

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
    <connection from="n13ton02" to=":n02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w1" to=":n02_c0" fromLane="0" toLane="0" tl="n02" linkIndex="6" dir="s" state="M"/>
    <connection from=":n02_w1" to="n02ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton02" to=":n02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n02_w2" to=":n02_c1" fromLane="0" toLane="0" tl="n02" linkIndex="7" dir="s" state="M"/>
    <connection from=":n02_w2" to="n02ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n01ton02" to=":n02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n12_w0" to=":n12_c2" fromLane="0" toLane="0" tl="n12" linkIndex="8" dir="s" state="M"/>
    <connection from=":n12_w0" to="n12ton02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton12" to=":n12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w1" to=":n12_c0" fromLane="0" toLane="0" tl="n12" linkIndex="6" dir="s" state="M"/>
    <connection from=":n12_w1" to="n12ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11ton12" to=":n12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n12_w2" to=":n12_c1" fromLane="0" toLane="0" tl="n12" linkIndex="7" dir="s" state="M"/>
    <connection from=":n12_w2" to="n12ton11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02ton12" to=":n12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c0" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c1" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_c2" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w0" to=":n13_c2" fromLane="0" toLane="0" tl="n13" linkIndex="8" dir="s" state="M"/>
    <connection from=":n13_w0" to="n13ton02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton13" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w1" to=":n13_c0" fromLane="0" toLane="0" tl="n13" linkIndex="6" dir="s" state="M"/>
    <connection from=":n13_w1" to="n13ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton13" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w2" to=":n13_c1" fromLane="0" toLane="0" tl="n13" linkIndex="7" dir="s" state="M"/>
    <connection from=":n13_w2" to="n13ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02ton13" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n21_w0" to=":n21_c2" fromLane="0" toLane="0" tl="n21" linkIndex="8" dir="s" state="M"/>
    <connection from=":n21_w0" to="n21ton11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31ton21" to=":n21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w1" to=":n21_c0" fromLane="0" toLane="0" tl="n21" linkIndex="6" dir="s" state="M"/>
    <connection from=":n21_w1" to="n21ton31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20ton21" to=":n21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n21_w2" to=":n21_c1" fromLane="0" toLane="0" tl="n21" linkIndex="7" dir="s" state="M"/>
    <connection from=":n21_w2" to="n21ton20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n11ton21" to=":n21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c0" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w0" to="n22ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton22" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w1" to=":n22_c0" fromLane="0" toLane="0" tl="n22" linkIndex="2" dir="s" state="M"/>
    <connection from=":n22_w1" to="n22ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton22" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c0" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c1" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c2" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w0" to=":n23_c2" fromLane="0" toLane="0" tl="n23" linkIndex="8" dir="s" state="M"/>
    <connection from=":n23_w0" to="n23ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton23" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w1" to=":n23_c0" fromLane="0" toLane="0" tl="n23" linkIndex="6" dir="s" state="M"/>
    <connection from=":n23_w1" to="n23ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22ton23" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w2" to=":n23_c1" fromLane="0" toLane="0" tl="n23" linkIndex="7" dir="s" state="M"/>
    <connection from=":n23_w2" to="n23ton22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton23" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_c0" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w0" to="n30ton20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton30" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w1" to=":n30_c0" fromLane="0" toLane="0" tl="n30" linkIndex="2" dir="s" state="M"/>
    <connection from=":n30_w1" to="n30ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n20ton30" to=":n30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c0" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c1" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_c2" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w0" to=":n31_c2" fromLane="0" toLane="0" tl="n31" linkIndex="8" dir="s" state="M"/>
    <connection from=":n31_w0" to="n31ton21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton31" to=":n31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w1" to=":n31_c0" fromLane="0" toLane="0" tl="n31" linkIndex="6" dir="s" state="M"/>
    <connection from=":n31_w1" to="n31ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton31" to=":n31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n31_w2" to=":n31_c1" fromLane="0" toLane="0" tl="n31" linkIndex="7" dir="s" state="M"/>
    <connection from=":n31_w2" to="n31ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n21ton31" to=":n31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n33_w0" to=":n33_c2" fromLane="0" toLane="0" tl="n33" linkIndex="8" dir="s" state="M"/>
    <connection from=":n33_w0" to="n33ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n42ton33" to=":n33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w1" to=":n33_c0" fromLane="0" toLane="0" tl="n33" linkIndex="6" dir="s" state="M"/>
    <connection from=":n33_w1" to="n33ton42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton33" to=":n33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n33_w2" to=":n33_c1" fromLane="0" toLane="0" tl="n33" linkIndex="7" dir="s" state="M"/>
    <connection from=":n33_w2" to="n33ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton33" to=":n33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c0" to=":n41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c1" to=":n41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_c2" to=":n41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w0" to=":n41_c2" fromLane="0" toLane="0" tl="n41" linkIndex="8" dir="s" state="M"/>
    <connection from=":n41_w0" to="n41ton31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n42ton41" to=":n41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w1" to=":n41_c0" fromLane="0" toLane="0" tl="n41" linkIndex="6" dir="s" state="M"/>
    <connection from=":n41_w1" to="n41ton42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n30ton41" to=":n41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n41_w2" to=":n41_c1" fromLane="0" toLane="0" tl="n41" linkIndex="7" dir="s" state="M"/>
    <connection from=":n41_w2" to="n41ton30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n31ton41" to=":n41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c0" to=":n42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c1" to=":n42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_c2" to=":n42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w0" to=":n42_c2" fromLane="0" toLane="0" tl="n42" linkIndex="8" dir="s" state="M"/>
    <connection from=":n42_w0" to="n42ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton42" to=":n42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w1" to=":n42_c0" fromLane="0" toLane="0" tl="n42" linkIndex="6" dir="s" state="M"/>
    <connection from=":n42_w1" to="n42ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton42" to=":n42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w2" to=":n42_c1" fromLane="0" toLane="0" tl="n42" linkIndex="7" dir="s" state="M"/>
    <connection from=":n42_w2" to="n42ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton42" to=":n42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
