<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T12:08:26.273814+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town02.nod.xml"/>
        <edge-files value="town02.edg.xml"/>
    </input>

    <output>
        <output-file value="town02.net.tmp.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,440.00,340.00" origBoundary="0.00,0.00,440.00,340.00" projParameter="!"/>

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
    <edge id=":n02_c0" function="crossing" crossingEdges="n02ton03 n03ton02">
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
    <edge id=":n03_0" function="internal">
        <lane id=":n03_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="-1.60,271.20 -1.60,248.80"/>
    </edge>
    <edge id=":n03_1" function="internal">
        <lane id=":n03_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="-1.60,271.20 -0.89,266.24"/>
    </edge>
    <edge id=":n03_6" function="internal">
        <lane id=":n03_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="-0.89,266.24 -0.80,265.60 1.60,261.60 5.60,259.20 11.20,258.40"/>
    </edge>
    <edge id=":n03_2" function="internal">
        <lane id=":n03_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="11.20,261.60 7.00,262.20 4.00,264.00 2.20,267.00 2.17,267.20"/>
    </edge>
    <edge id=":n03_3" function="internal">
        <lane id=":n03_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="11.20,261.60 5.60,260.80 1.60,258.40 -0.80,254.40 -1.03,252.80"/>
    </edge>
    <edge id=":n03_7" function="internal">
        <lane id=":n03_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="2.17,267.20 1.60,271.20"/>
    </edge>
    <edge id=":n03_8" function="internal">
        <lane id=":n03_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="-1.03,252.80 -1.60,248.80"/>
    </edge>
    <edge id=":n03_4" function="internal">
        <lane id=":n03_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="1.60,248.80 2.20,253.00 4.00,256.00 7.00,257.80 7.20,257.83"/>
    </edge>
    <edge id=":n03_5" function="internal">
        <lane id=":n03_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="1.60,248.80 1.60,271.20"/>
    </edge>
    <edge id=":n03_9" function="internal">
        <lane id=":n03_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="7.20,257.83 11.20,258.40"/>
    </edge>
    <edge id=":n03_c0" function="crossing" crossingEdges="n03ton14 n14ton03">
        <lane id=":n03_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,269.20 -3.20,269.20" outlineShape="3.20,271.20 -3.20,271.20 -3.20,267.20 3.94,267.20 3.42,268.76"/>
    </edge>
    <edge id=":n03_c1" function="crossing" crossingEdges="n03ton13 n13ton03">
        <lane id=":n03_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="9.20,256.80 9.20,263.20" outlineShape="11.20,256.80 11.20,263.20 8.76,263.42 7.20,263.94 7.20,256.06 8.76,256.58"/>
    </edge>
    <edge id=":n03_c2" function="crossing" crossingEdges="n03ton02 n02ton03">
        <lane id=":n03_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,250.80 3.20,250.80" outlineShape="-3.20,248.80 3.20,248.80 3.42,251.24 3.94,252.80 -3.20,252.80"/>
    </edge>
    <edge id=":n03_w0" function="walkingarea">
        <lane id=":n03_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="-3.20,252.80 -3.20,248.80 -5.20,248.80 -5.20,271.20 -3.20,271.20 -3.20,267.20"/>
    </edge>
    <edge id=":n03_w1" function="walkingarea">
        <lane id=":n03_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="3.20,271.20 5.20,271.20 11.20,265.20 11.20,263.20 8.76,263.42 6.76,264.09 5.20,265.20 4.09,266.76 3.42,268.76"/>
    </edge>
    <edge id=":n03_w2" function="walkingarea">
        <lane id=":n03_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="11.20,256.80 11.20,254.80 5.20,248.80 3.20,248.80 3.42,251.24 4.09,253.24 5.20,254.80 6.76,255.91 8.76,256.58"/>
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
    <edge id=":n12_2" function="internal">
        <lane id=":n12_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="88.40,201.20 89.11,196.24"/>
    </edge>
    <edge id=":n12_12" function="internal">
        <lane id=":n12_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="82.80,192.17 78.80,191.60"/>
    </edge>
    <edge id=":n12_13" function="internal">
        <lane id=":n12_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="89.11,196.24 89.20,195.60 91.60,191.60 95.60,189.20 101.20,188.40"/>
    </edge>
    <edge id=":n12_3" function="internal">
        <lane id=":n12_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="101.20,191.60 97.00,192.20 94.00,194.00 92.20,197.00 92.17,197.20"/>
    </edge>
    <edge id=":n12_4" function="internal">
        <lane id=":n12_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.20,191.60 78.80,191.60"/>
    </edge>
    <edge id=":n12_5" function="internal">
        <lane id=":n12_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.20,191.60 96.24,190.89"/>
    </edge>
    <edge id=":n12_14" function="internal">
        <lane id=":n12_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="92.17,197.20 91.60,201.20"/>
    </edge>
    <edge id=":n12_15" function="internal">
        <lane id=":n12_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="96.24,190.89 95.60,190.80 91.60,188.40 89.20,184.40 88.40,178.80"/>
    </edge>
    <edge id=":n12_6" function="internal">
        <lane id=":n12_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="91.60,178.80 92.20,183.00 94.00,186.00 97.00,187.80 97.20,187.83"/>
    </edge>
    <edge id=":n12_7" function="internal">
        <lane id=":n12_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="91.60,178.80 91.60,201.20"/>
    </edge>
    <edge id=":n12_8" function="internal">
        <lane id=":n12_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="91.60,178.80 90.89,183.76"/>
    </edge>
    <edge id=":n12_16" function="internal">
        <lane id=":n12_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.20,187.83 101.20,188.40"/>
    </edge>
    <edge id=":n12_17" function="internal">
        <lane id=":n12_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="90.89,183.76 90.80,184.40 88.40,188.40 84.40,190.80 78.80,191.60"/>
    </edge>
    <edge id=":n12_9" function="internal">
        <lane id=":n12_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="78.80,188.40 83.00,187.80 86.00,186.00 87.80,183.00 87.83,182.80"/>
    </edge>
    <edge id=":n12_10" function="internal">
        <lane id=":n12_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="78.80,188.40 101.20,188.40"/>
    </edge>
    <edge id=":n12_11" function="internal">
        <lane id=":n12_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="78.80,188.40 83.76,189.11"/>
    </edge>
    <edge id=":n12_18" function="internal">
        <lane id=":n12_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="87.83,182.80 88.40,178.80"/>
    </edge>
    <edge id=":n12_19" function="internal">
        <lane id=":n12_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="83.76,189.11 84.40,189.20 88.40,191.60 90.80,195.60 91.60,201.20"/>
    </edge>
    <edge id=":n12_c0" function="crossing" crossingEdges="n12ton13 n13ton12">
        <lane id=":n12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,199.20 86.80,199.20" outlineShape="93.30,201.20 86.70,201.20 86.58,198.76 86.06,197.20 93.94,197.20 93.42,198.76"/>
    </edge>
    <edge id=":n12_c1" function="crossing" crossingEdges="n12ton22 n22ton12">
        <lane id=":n12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="99.20,186.80 99.20,193.20" outlineShape="101.20,186.70 101.20,193.30 98.76,193.42 97.20,193.94 97.20,186.06 98.76,186.58"/>
    </edge>
    <edge id=":n12_c2" function="crossing" crossingEdges="n12ton11 n11ton12">
        <lane id=":n12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,180.80 93.20,180.80" outlineShape="86.70,178.80 93.30,178.80 93.42,181.24 93.94,182.80 86.06,182.80 86.58,181.24"/>
    </edge>
    <edge id=":n12_c3" function="crossing" crossingEdges="n12ton02 n02ton12">
        <lane id=":n12_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,193.20 80.80,186.80" outlineShape="78.80,193.30 78.80,186.70 81.24,186.58 82.80,186.06 82.80,193.94 81.24,193.42"/>
    </edge>
    <edge id=":n12_w0" function="walkingarea">
        <lane id=":n12_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="78.80,193.20 78.80,195.20 84.80,201.20 86.80,201.20 86.58,198.76 85.91,196.76 84.80,195.20 83.24,194.09 81.24,193.42"/>
    </edge>
    <edge id=":n12_w1" function="walkingarea">
        <lane id=":n12_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="93.20,201.20 95.20,201.20 101.20,195.20 101.20,193.20 98.76,193.42 96.76,194.09 95.20,195.20 94.09,196.76 93.42,198.76"/>
    </edge>
    <edge id=":n12_w2" function="walkingarea">
        <lane id=":n12_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="101.20,186.80 101.20,184.80 95.20,178.80 93.20,178.80 93.42,181.24 94.09,183.24 95.20,184.80 96.76,185.91 98.76,186.58"/>
    </edge>
    <edge id=":n12_w3" function="walkingarea">
        <lane id=":n12_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="86.80,178.80 84.80,178.80 78.80,184.80 78.80,186.80 81.24,186.58 83.24,185.91 84.80,184.80 85.91,183.24 86.58,181.24"/>
    </edge>
    <edge id=":n13_0" function="internal">
        <lane id=":n13_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="88.40,271.20 87.80,267.00 86.00,264.00 83.00,262.20 82.80,262.17"/>
    </edge>
    <edge id=":n13_1" function="internal">
        <lane id=":n13_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="88.40,271.20 88.40,248.80"/>
    </edge>
    <edge id=":n13_6" function="internal">
        <lane id=":n13_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="82.80,262.17 78.80,261.60"/>
    </edge>
    <edge id=":n13_2" function="internal">
        <lane id=":n13_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="91.60,248.80 91.60,271.20"/>
    </edge>
    <edge id=":n13_3" function="internal">
        <lane id=":n13_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="91.60,248.80 90.89,253.76"/>
    </edge>
    <edge id=":n13_7" function="internal">
        <lane id=":n13_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="90.89,253.76 90.80,254.40 88.40,258.40 84.40,260.80 78.80,261.60"/>
    </edge>
    <edge id=":n13_4" function="internal">
        <lane id=":n13_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="78.80,258.40 83.00,257.80 86.00,256.00 87.80,253.00 87.83,252.80"/>
    </edge>
    <edge id=":n13_5" function="internal">
        <lane id=":n13_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="78.80,258.40 84.40,259.20 88.40,261.60 90.80,265.60 91.03,267.20"/>
    </edge>
    <edge id=":n13_8" function="internal">
        <lane id=":n13_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="87.83,252.80 88.40,248.80"/>
    </edge>
    <edge id=":n13_9" function="internal">
        <lane id=":n13_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="91.03,267.20 91.60,271.20"/>
    </edge>
    <edge id=":n13_c0" function="crossing" crossingEdges="n13ton14 n14ton13">
        <lane id=":n13_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.20,269.20 86.80,269.20" outlineShape="93.30,271.20 86.70,271.20 86.58,268.76 86.06,267.20 93.20,267.20"/>
    </edge>
    <edge id=":n13_c1" function="crossing" crossingEdges="n13ton12 n12ton13">
        <lane id=":n13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,250.80 93.20,250.80" outlineShape="86.70,248.80 93.30,248.80 93.20,252.80 86.06,252.80 86.58,251.24"/>
    </edge>
    <edge id=":n13_c2" function="crossing" crossingEdges="n13ton03 n03ton13">
        <lane id=":n13_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,263.20 80.80,256.80" outlineShape="78.80,263.20 78.80,256.80 81.24,256.58 82.80,256.06 82.80,263.94 81.24,263.42"/>
    </edge>
    <edge id=":n13_w0" function="walkingarea">
        <lane id=":n13_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="78.80,263.20 78.80,265.20 84.80,271.20 86.80,271.20 86.58,268.76 85.91,266.76 84.80,265.20 83.24,264.09 81.24,263.42"/>
    </edge>
    <edge id=":n13_w1" function="walkingarea">
        <lane id=":n13_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="93.20,267.20 93.20,271.20 95.20,271.20 95.20,248.80 93.20,248.80 93.20,252.80"/>
    </edge>
    <edge id=":n13_w2" function="walkingarea">
        <lane id=":n13_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="86.80,248.80 84.80,248.80 78.80,254.80 78.80,256.80 81.24,256.58 83.24,255.91 84.80,254.80 85.91,253.24 86.58,251.24"/>
    </edge>
    <edge id=":n14_0" function="internal">
        <lane id=":n14_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="101.20,341.60 78.80,341.60"/>
    </edge>
    <edge id=":n14_1" function="internal">
        <lane id=":n14_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="101.20,341.60 96.24,340.89"/>
    </edge>
    <edge id=":n14_6" function="internal">
        <lane id=":n14_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="96.24,340.89 95.60,340.80 91.60,338.40 89.20,334.40 88.40,328.80"/>
    </edge>
    <edge id=":n14_2" function="internal">
        <lane id=":n14_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="91.60,328.80 92.20,333.00 94.00,336.00 97.00,337.80 97.20,337.83"/>
    </edge>
    <edge id=":n14_3" function="internal">
        <lane id=":n14_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="91.60,328.80 90.80,334.40 88.40,338.40 84.40,340.80 82.80,341.03"/>
    </edge>
    <edge id=":n14_7" function="internal">
        <lane id=":n14_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="97.20,337.83 101.20,338.40"/>
    </edge>
    <edge id=":n14_8" function="internal">
        <lane id=":n14_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="82.80,341.03 78.80,341.60"/>
    </edge>
    <edge id=":n14_4" function="internal">
        <lane id=":n14_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="78.80,338.40 83.00,337.80 86.00,336.00 87.80,333.00 87.83,332.80"/>
    </edge>
    <edge id=":n14_5" function="internal">
        <lane id=":n14_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="78.80,338.40 101.20,338.40"/>
    </edge>
    <edge id=":n14_9" function="internal">
        <lane id=":n14_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="87.83,332.80 88.40,328.80"/>
    </edge>
    <edge id=":n14_c0" function="crossing" crossingEdges="n14ton24 n24ton14">
        <lane id=":n14_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="99.20,336.80 99.20,343.20" outlineShape="101.20,336.80 101.20,343.20 97.20,343.20 97.20,336.06 98.76,336.58"/>
    </edge>
    <edge id=":n14_c1" function="crossing" crossingEdges="n14ton13 n13ton14">
        <lane id=":n14_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="86.80,330.80 93.20,330.80" outlineShape="86.70,328.80 93.30,328.80 93.42,331.24 93.94,332.80 86.06,332.80 86.58,331.24"/>
    </edge>
    <edge id=":n14_c2" function="crossing" crossingEdges="n14ton03 n03ton14">
        <lane id=":n14_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="80.80,343.20 80.80,336.80" outlineShape="78.80,343.20 78.80,336.80 81.24,336.58 82.80,336.06 82.80,343.20"/>
    </edge>
    <edge id=":n14_w0" function="walkingarea">
        <lane id=":n14_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="82.80,343.20 78.80,343.20 78.80,345.20 101.20,345.20 101.20,343.20 97.20,343.20"/>
    </edge>
    <edge id=":n14_w1" function="walkingarea">
        <lane id=":n14_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="101.20,336.80 101.20,334.80 95.20,328.80 93.20,328.80 93.42,331.24 94.09,333.24 95.20,334.80 96.76,335.91 98.76,336.58"/>
    </edge>
    <edge id=":n14_w2" function="walkingarea">
        <lane id=":n14_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="86.80,328.80 84.80,328.80 78.80,334.80 78.80,336.80 81.24,336.58 83.24,335.91 84.80,334.80 85.91,333.24 86.58,331.24"/>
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
        <lane id=":n22_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="168.40,201.20 167.80,197.00 166.00,194.00 163.00,192.20 162.80,192.17"/>
    </edge>
    <edge id=":n22_1" function="internal">
        <lane id=":n22_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="168.40,201.20 169.20,195.60 171.60,191.60 175.60,189.20 177.20,188.97"/>
    </edge>
    <edge id=":n22_6" function="internal">
        <lane id=":n22_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="162.80,192.17 158.80,191.60"/>
    </edge>
    <edge id=":n22_7" function="internal">
        <lane id=":n22_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="177.20,188.97 181.20,188.40"/>
    </edge>
    <edge id=":n22_2" function="internal">
        <lane id=":n22_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="181.20,191.60 177.00,192.20 174.00,194.00 172.20,197.00 172.17,197.20"/>
    </edge>
    <edge id=":n22_3" function="internal">
        <lane id=":n22_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="181.20,191.60 158.80,191.60"/>
    </edge>
    <edge id=":n22_8" function="internal">
        <lane id=":n22_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="172.17,197.20 171.60,201.20"/>
    </edge>
    <edge id=":n22_4" function="internal">
        <lane id=":n22_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="158.80,188.40 181.20,188.40"/>
    </edge>
    <edge id=":n22_5" function="internal">
        <lane id=":n22_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="158.80,188.40 163.76,189.11"/>
    </edge>
    <edge id=":n22_9" function="internal">
        <lane id=":n22_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="163.76,189.11 164.40,189.20 168.40,191.60 170.80,195.60 171.60,201.20"/>
    </edge>
    <edge id=":n22_c0" function="crossing" crossingEdges="n22ton23 n23ton22">
        <lane id=":n22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,199.20 166.80,199.20" outlineShape="173.30,201.20 166.70,201.20 166.58,198.76 166.06,197.20 173.94,197.20 173.42,198.76"/>
    </edge>
    <edge id=":n22_c1" function="crossing" crossingEdges="n22ton32 n32ton22">
        <lane id=":n22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.20,186.80 179.20,193.20" outlineShape="181.20,186.70 181.20,193.30 178.76,193.42 177.20,193.94 177.20,186.80"/>
    </edge>
    <edge id=":n22_c2" function="crossing" crossingEdges="n22ton12 n12ton22">
        <lane id=":n22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="160.80,193.20 160.80,186.80" outlineShape="158.80,193.30 158.80,186.70 162.80,186.80 162.80,193.94 161.24,193.42"/>
    </edge>
    <edge id=":n22_w0" function="walkingarea">
        <lane id=":n22_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="158.80,193.20 158.80,195.20 164.80,201.20 166.80,201.20 166.58,198.76 165.91,196.76 164.80,195.20 163.24,194.09 161.24,193.42"/>
    </edge>
    <edge id=":n22_w1" function="walkingarea">
        <lane id=":n22_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="173.20,201.20 175.20,201.20 181.20,195.20 181.20,193.20 178.76,193.42 176.76,194.09 175.20,195.20 174.09,196.76 173.42,198.76"/>
    </edge>
    <edge id=":n22_w2" function="walkingarea">
        <lane id=":n22_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="177.20,186.80 181.20,186.80 181.20,184.80 158.80,184.80 158.80,186.80 162.80,186.80"/>
    </edge>
    <edge id=":n23_0" function="internal">
        <lane id=":n23_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="168.40,271.20 168.40,248.80"/>
    </edge>
    <edge id=":n23_1" function="internal">
        <lane id=":n23_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="168.40,271.20 169.11,266.24"/>
    </edge>
    <edge id=":n23_6" function="internal">
        <lane id=":n23_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="169.11,266.24 169.20,265.60 171.60,261.60 175.60,259.20 181.20,258.40"/>
    </edge>
    <edge id=":n23_2" function="internal">
        <lane id=":n23_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="181.20,261.60 177.00,262.20 174.00,264.00 172.20,267.00 172.17,267.20"/>
    </edge>
    <edge id=":n23_3" function="internal">
        <lane id=":n23_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="181.20,261.60 175.60,260.80 171.60,258.40 169.20,254.40 168.97,252.80"/>
    </edge>
    <edge id=":n23_7" function="internal">
        <lane id=":n23_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="172.17,267.20 171.60,271.20"/>
    </edge>
    <edge id=":n23_8" function="internal">
        <lane id=":n23_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="168.97,252.80 168.40,248.80"/>
    </edge>
    <edge id=":n23_4" function="internal">
        <lane id=":n23_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="171.60,248.80 172.20,253.00 174.00,256.00 177.00,257.80 177.20,257.83"/>
    </edge>
    <edge id=":n23_5" function="internal">
        <lane id=":n23_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="171.60,248.80 171.60,271.20"/>
    </edge>
    <edge id=":n23_9" function="internal">
        <lane id=":n23_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="177.20,257.83 181.20,258.40"/>
    </edge>
    <edge id=":n23_c0" function="crossing" crossingEdges="n23ton24 n24ton23">
        <lane id=":n23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="173.20,269.20 166.80,269.20" outlineShape="173.30,271.20 166.70,271.20 166.80,267.20 173.94,267.20 173.42,268.76"/>
    </edge>
    <edge id=":n23_c1" function="crossing" crossingEdges="n23ton33 n33ton23">
        <lane id=":n23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.20,256.80 179.20,263.20" outlineShape="181.20,256.80 181.20,263.20 178.76,263.42 177.20,263.94 177.20,256.06 178.76,256.58"/>
    </edge>
    <edge id=":n23_c2" function="crossing" crossingEdges="n23ton22 n22ton23">
        <lane id=":n23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,250.80 173.20,250.80" outlineShape="166.70,248.80 173.30,248.80 173.42,251.24 173.94,252.80 166.80,252.80"/>
    </edge>
    <edge id=":n23_w0" function="walkingarea">
        <lane id=":n23_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="166.80,252.80 166.80,248.80 164.80,248.80 164.80,271.20 166.80,271.20 166.80,267.20"/>
    </edge>
    <edge id=":n23_w1" function="walkingarea">
        <lane id=":n23_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="173.20,271.20 175.20,271.20 181.20,265.20 181.20,263.20 178.76,263.42 176.76,264.09 175.20,265.20 174.09,266.76 173.42,268.76"/>
    </edge>
    <edge id=":n23_w2" function="walkingarea">
        <lane id=":n23_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="181.20,256.80 181.20,254.80 175.20,248.80 173.20,248.80 173.42,251.24 174.09,253.24 175.20,254.80 176.76,255.91 178.76,256.58"/>
    </edge>
    <edge id=":n24_0" function="internal">
        <lane id=":n24_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="181.20,341.60 158.80,341.60"/>
    </edge>
    <edge id=":n24_1" function="internal">
        <lane id=":n24_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="181.20,341.60 176.24,340.89"/>
    </edge>
    <edge id=":n24_6" function="internal">
        <lane id=":n24_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="176.24,340.89 175.60,340.80 171.60,338.40 169.20,334.40 168.40,328.80"/>
    </edge>
    <edge id=":n24_2" function="internal">
        <lane id=":n24_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="171.60,328.80 172.20,333.00 174.00,336.00 177.00,337.80 177.20,337.83"/>
    </edge>
    <edge id=":n24_3" function="internal">
        <lane id=":n24_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="171.60,328.80 170.80,334.40 168.40,338.40 164.40,340.80 162.80,341.03"/>
    </edge>
    <edge id=":n24_7" function="internal">
        <lane id=":n24_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="177.20,337.83 181.20,338.40"/>
    </edge>
    <edge id=":n24_8" function="internal">
        <lane id=":n24_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="162.80,341.03 158.80,341.60"/>
    </edge>
    <edge id=":n24_4" function="internal">
        <lane id=":n24_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="158.80,338.40 163.00,337.80 166.00,336.00 167.80,333.00 167.83,332.80"/>
    </edge>
    <edge id=":n24_5" function="internal">
        <lane id=":n24_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="158.80,338.40 181.20,338.40"/>
    </edge>
    <edge id=":n24_9" function="internal">
        <lane id=":n24_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="167.83,332.80 168.40,328.80"/>
    </edge>
    <edge id=":n24_c0" function="crossing" crossingEdges="n24ton34 n34ton24">
        <lane id=":n24_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="179.20,336.80 179.20,343.20" outlineShape="181.20,336.80 181.20,343.20 177.20,343.20 177.20,336.06 178.76,336.58"/>
    </edge>
    <edge id=":n24_c1" function="crossing" crossingEdges="n24ton23 n23ton24">
        <lane id=":n24_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.80,330.80 173.20,330.80" outlineShape="166.70,328.80 173.30,328.80 173.42,331.24 173.94,332.80 166.06,332.80 166.58,331.24"/>
    </edge>
    <edge id=":n24_c2" function="crossing" crossingEdges="n24ton14 n14ton24">
        <lane id=":n24_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="160.80,343.20 160.80,336.80" outlineShape="158.80,343.20 158.80,336.80 161.24,336.58 162.80,336.06 162.80,343.20"/>
    </edge>
    <edge id=":n24_w0" function="walkingarea">
        <lane id=":n24_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="162.80,343.20 158.80,343.20 158.80,345.20 181.20,345.20 181.20,343.20 177.20,343.20"/>
    </edge>
    <edge id=":n24_w1" function="walkingarea">
        <lane id=":n24_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="181.20,336.80 181.20,334.80 175.20,328.80 173.20,328.80 173.42,331.24 174.09,333.24 175.20,334.80 176.76,335.91 178.76,336.58"/>
    </edge>
    <edge id=":n24_w2" function="walkingarea">
        <lane id=":n24_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="166.80,328.80 164.80,328.80 158.80,334.80 158.80,336.80 161.24,336.58 163.24,335.91 164.80,334.80 165.91,333.24 166.58,331.24"/>
    </edge>
    <edge id=":n30_0" function="internal">
        <lane id=":n30_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" shape="282.00,1.60 278.00,1.60"/>
    </edge>
    <edge id=":n30_1" function="internal">
        <lane id=":n30_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" shape="278.00,-1.60 282.00,-1.60"/>
    </edge>
    <edge id=":n30_c0" function="crossing" crossingEdges="n30ton40 n40ton30">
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
        <lane id=":n33_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="278.40,271.20 277.80,267.00 276.00,264.00 273.00,262.20 272.80,262.17"/>
    </edge>
    <edge id=":n33_1" function="internal">
        <lane id=":n33_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="278.40,271.20 278.40,248.80"/>
    </edge>
    <edge id=":n33_2" function="internal">
        <lane id=":n33_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="278.40,271.20 279.11,266.24"/>
    </edge>
    <edge id=":n33_12" function="internal">
        <lane id=":n33_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="272.80,262.17 268.80,261.60"/>
    </edge>
    <edge id=":n33_13" function="internal">
        <lane id=":n33_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="279.11,266.24 279.20,265.60 281.60,261.60 285.60,259.20 291.20,258.40"/>
    </edge>
    <edge id=":n33_3" function="internal">
        <lane id=":n33_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="291.20,261.60 287.00,262.20 284.00,264.00 282.20,267.00 282.17,267.20"/>
    </edge>
    <edge id=":n33_4" function="internal">
        <lane id=":n33_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="291.20,261.60 268.80,261.60"/>
    </edge>
    <edge id=":n33_5" function="internal">
        <lane id=":n33_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="291.20,261.60 286.24,260.89"/>
    </edge>
    <edge id=":n33_14" function="internal">
        <lane id=":n33_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="282.17,267.20 281.60,271.20"/>
    </edge>
    <edge id=":n33_15" function="internal">
        <lane id=":n33_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="286.24,260.89 285.60,260.80 281.60,258.40 279.20,254.40 278.40,248.80"/>
    </edge>
    <edge id=":n33_6" function="internal">
        <lane id=":n33_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="281.60,248.80 282.20,253.00 284.00,256.00 287.00,257.80 287.20,257.83"/>
    </edge>
    <edge id=":n33_7" function="internal">
        <lane id=":n33_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="281.60,248.80 281.60,271.20"/>
    </edge>
    <edge id=":n33_8" function="internal">
        <lane id=":n33_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="281.60,248.80 280.89,253.76"/>
    </edge>
    <edge id=":n33_16" function="internal">
        <lane id=":n33_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="287.20,257.83 291.20,258.40"/>
    </edge>
    <edge id=":n33_17" function="internal">
        <lane id=":n33_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="280.89,253.76 280.80,254.40 278.40,258.40 274.40,260.80 268.80,261.60"/>
    </edge>
    <edge id=":n33_9" function="internal">
        <lane id=":n33_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="268.80,258.40 273.00,257.80 276.00,256.00 277.80,253.00 277.83,252.80"/>
    </edge>
    <edge id=":n33_10" function="internal">
        <lane id=":n33_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="268.80,258.40 291.20,258.40"/>
    </edge>
    <edge id=":n33_11" function="internal">
        <lane id=":n33_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="268.80,258.40 273.76,259.11"/>
    </edge>
    <edge id=":n33_18" function="internal">
        <lane id=":n33_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="277.83,252.80 278.40,248.80"/>
    </edge>
    <edge id=":n33_19" function="internal">
        <lane id=":n33_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="273.76,259.11 274.40,259.20 278.40,261.60 280.80,265.60 281.60,271.20"/>
    </edge>
    <edge id=":n33_c0" function="crossing" crossingEdges="n33ton34 n34ton33">
        <lane id=":n33_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="283.20,269.20 276.80,269.20" outlineShape="283.20,271.20 276.80,271.20 276.58,268.76 276.06,267.20 283.94,267.20 283.42,268.76"/>
    </edge>
    <edge id=":n33_c1" function="crossing" crossingEdges="n33ton43 n43ton33">
        <lane id=":n33_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.20,256.80 289.20,263.20" outlineShape="291.20,256.80 291.20,263.20 288.76,263.42 287.20,263.94 287.20,256.06 288.76,256.58"/>
    </edge>
    <edge id=":n33_c2" function="crossing" crossingEdges="n33ton32 n32ton33">
        <lane id=":n33_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="276.80,250.80 283.20,250.80" outlineShape="276.80,248.80 283.20,248.80 283.42,251.24 283.94,252.80 276.06,252.80 276.58,251.24"/>
    </edge>
    <edge id=":n33_c3" function="crossing" crossingEdges="n33ton23 n23ton33">
        <lane id=":n33_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="270.80,263.20 270.80,256.80" outlineShape="268.80,263.20 268.80,256.80 271.24,256.58 272.80,256.06 272.80,263.94 271.24,263.42"/>
    </edge>
    <edge id=":n33_w0" function="walkingarea">
        <lane id=":n33_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="268.80,263.20 268.80,265.20 274.80,271.20 276.80,271.20 276.58,268.76 275.91,266.76 274.80,265.20 273.24,264.09 271.24,263.42"/>
    </edge>
    <edge id=":n33_w1" function="walkingarea">
        <lane id=":n33_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="283.20,271.20 285.20,271.20 291.20,265.20 291.20,263.20 288.76,263.42 286.76,264.09 285.20,265.20 284.09,266.76 283.42,268.76"/>
    </edge>
    <edge id=":n33_w2" function="walkingarea">
        <lane id=":n33_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="291.20,256.80 291.20,254.80 285.20,248.80 283.20,248.80 283.42,251.24 284.09,253.24 285.20,254.80 286.76,255.91 288.76,256.58"/>
    </edge>
    <edge id=":n33_w3" function="walkingarea">
        <lane id=":n33_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="276.80,248.80 274.80,248.80 268.80,254.80 268.80,256.80 271.24,256.58 273.24,255.91 274.80,254.80 275.91,253.24 276.58,251.24"/>
    </edge>
    <edge id=":n34_0" function="internal">
        <lane id=":n34_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="291.20,341.60 268.80,341.60"/>
    </edge>
    <edge id=":n34_1" function="internal">
        <lane id=":n34_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="291.20,341.60 286.24,340.89"/>
    </edge>
    <edge id=":n34_6" function="internal">
        <lane id=":n34_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="286.24,340.89 285.60,340.80 281.60,338.40 279.20,334.40 278.40,328.80"/>
    </edge>
    <edge id=":n34_2" function="internal">
        <lane id=":n34_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="281.60,328.80 282.20,333.00 284.00,336.00 287.00,337.80 287.20,337.83"/>
    </edge>
    <edge id=":n34_3" function="internal">
        <lane id=":n34_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="281.60,328.80 280.80,334.40 278.40,338.40 274.40,340.80 272.80,341.03"/>
    </edge>
    <edge id=":n34_7" function="internal">
        <lane id=":n34_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="287.20,337.83 291.20,338.40"/>
    </edge>
    <edge id=":n34_8" function="internal">
        <lane id=":n34_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="272.80,341.03 268.80,341.60"/>
    </edge>
    <edge id=":n34_4" function="internal">
        <lane id=":n34_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="268.80,338.40 273.00,337.80 276.00,336.00 277.80,333.00 277.83,332.80"/>
    </edge>
    <edge id=":n34_5" function="internal">
        <lane id=":n34_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="268.80,338.40 291.20,338.40"/>
    </edge>
    <edge id=":n34_9" function="internal">
        <lane id=":n34_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="277.83,332.80 278.40,328.80"/>
    </edge>
    <edge id=":n34_c0" function="crossing" crossingEdges="n34ton44 n44ton34">
        <lane id=":n34_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="289.20,336.80 289.20,343.20" outlineShape="291.20,336.80 291.20,343.20 287.20,343.20 287.20,336.06 288.76,336.58"/>
    </edge>
    <edge id=":n34_c1" function="crossing" crossingEdges="n34ton33 n33ton34">
        <lane id=":n34_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="276.80,330.80 283.20,330.80" outlineShape="276.80,328.80 283.20,328.80 283.42,331.24 283.94,332.80 276.06,332.80 276.58,331.24"/>
    </edge>
    <edge id=":n34_c2" function="crossing" crossingEdges="n34ton24 n24ton34">
        <lane id=":n34_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="270.80,343.20 270.80,336.80" outlineShape="268.80,343.20 268.80,336.80 271.24,336.58 272.80,336.06 272.80,343.20"/>
    </edge>
    <edge id=":n34_w0" function="walkingarea">
        <lane id=":n34_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="272.80,343.20 268.80,343.20 268.80,345.20 291.20,345.20 291.20,343.20 287.20,343.20"/>
    </edge>
    <edge id=":n34_w1" function="walkingarea">
        <lane id=":n34_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="291.20,336.80 291.20,334.80 285.20,328.80 283.20,328.80 283.42,331.24 284.09,333.24 285.20,334.80 286.76,335.91 288.76,336.58"/>
    </edge>
    <edge id=":n34_w2" function="walkingarea">
        <lane id=":n34_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="276.80,328.80 274.80,328.80 268.80,334.80 268.80,336.80 271.24,336.58 273.24,335.91 274.80,334.80 275.91,333.24 276.58,331.24"/>
    </edge>
    <edge id=":n40_0" function="internal">
        <lane id=":n40_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="348.40,11.20 347.80,7.00 346.00,4.00 343.00,2.20 342.80,2.17"/>
    </edge>
    <edge id=":n40_1" function="internal">
        <lane id=":n40_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="348.40,11.20 349.20,5.60 351.60,1.60 355.60,-0.80 357.20,-1.03"/>
    </edge>
    <edge id=":n40_6" function="internal">
        <lane id=":n40_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="342.80,2.17 338.80,1.60"/>
    </edge>
    <edge id=":n40_7" function="internal">
        <lane id=":n40_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="357.20,-1.03 361.20,-1.60"/>
    </edge>
    <edge id=":n40_2" function="internal">
        <lane id=":n40_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="361.20,1.60 357.00,2.20 354.00,4.00 352.20,7.00 352.17,7.20"/>
    </edge>
    <edge id=":n40_3" function="internal">
        <lane id=":n40_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="361.20,1.60 338.80,1.60"/>
    </edge>
    <edge id=":n40_8" function="internal">
        <lane id=":n40_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="352.17,7.20 351.60,11.20"/>
    </edge>
    <edge id=":n40_4" function="internal">
        <lane id=":n40_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="338.80,-1.60 361.20,-1.60"/>
    </edge>
    <edge id=":n40_5" function="internal">
        <lane id=":n40_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="338.80,-1.60 343.76,-0.89"/>
    </edge>
    <edge id=":n40_9" function="internal">
        <lane id=":n40_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="343.76,-0.89 344.40,-0.80 348.40,1.60 350.80,5.60 351.60,11.20"/>
    </edge>
    <edge id=":n40_c0" function="crossing" crossingEdges="n40ton41 n41ton40">
        <lane id=":n40_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="353.20,9.20 346.80,9.20" outlineShape="353.20,11.20 346.80,11.20 346.58,8.76 346.06,7.20 353.94,7.20 353.42,8.76"/>
    </edge>
    <edge id=":n40_c1" function="crossing" crossingEdges="n40ton51 n51ton40">
        <lane id=":n40_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="359.20,-3.20 359.20,3.20" outlineShape="361.20,-3.20 361.20,3.30 361.20,3.20 358.76,3.42 357.20,3.94 357.20,-3.20"/>
    </edge>
    <edge id=":n40_c2" function="crossing" crossingEdges="n40ton30 n30ton40">
        <lane id=":n40_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,3.20 340.80,-3.20" outlineShape="338.80,3.20 338.80,-3.20 342.80,-3.20 342.80,3.94 341.24,3.42"/>
    </edge>
    <edge id=":n40_w0" function="walkingarea">
        <lane id=":n40_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="338.80,3.20 338.80,5.20 344.80,11.20 346.80,11.20 346.58,8.76 345.91,6.76 344.80,5.20 343.24,4.09 341.24,3.42"/>
    </edge>
    <edge id=":n40_w1" function="walkingarea">
        <lane id=":n40_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="353.20,11.20 355.20,11.20 361.20,5.20 361.20,3.20 358.76,3.42 356.76,4.09 355.20,5.20 354.09,6.76 353.42,8.76"/>
    </edge>
    <edge id=":n40_w2" function="walkingarea">
        <lane id=":n40_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="357.20,-3.20 361.20,-3.20 361.20,-5.20 338.80,-5.20 338.80,-3.20 342.80,-3.20"/>
    </edge>
    <edge id=":n41_0" function="internal">
        <lane id=":n41_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="348.40,91.20 347.80,87.00 346.00,84.00 343.00,82.20 342.80,82.17"/>
    </edge>
    <edge id=":n41_1" function="internal">
        <lane id=":n41_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="348.40,91.20 348.40,68.80"/>
    </edge>
    <edge id=":n41_2" function="internal">
        <lane id=":n41_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="348.40,91.20 349.11,86.24"/>
    </edge>
    <edge id=":n41_12" function="internal">
        <lane id=":n41_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="342.80,82.17 338.80,81.60"/>
    </edge>
    <edge id=":n41_13" function="internal">
        <lane id=":n41_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="349.11,86.24 349.20,85.60 351.60,81.60 355.60,79.20 361.20,78.40"/>
    </edge>
    <edge id=":n41_3" function="internal">
        <lane id=":n41_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="361.20,81.60 357.00,82.20 354.00,84.00 352.20,87.00 352.17,87.20"/>
    </edge>
    <edge id=":n41_4" function="internal">
        <lane id=":n41_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="361.20,81.60 338.80,81.60"/>
    </edge>
    <edge id=":n41_5" function="internal">
        <lane id=":n41_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="361.20,81.60 356.24,80.89"/>
    </edge>
    <edge id=":n41_14" function="internal">
        <lane id=":n41_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="352.17,87.20 351.60,91.20"/>
    </edge>
    <edge id=":n41_15" function="internal">
        <lane id=":n41_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="356.24,80.89 355.60,80.80 351.60,78.40 349.20,74.40 348.40,68.80"/>
    </edge>
    <edge id=":n41_6" function="internal">
        <lane id=":n41_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="351.60,68.80 352.20,73.00 354.00,76.00 357.00,77.80 357.20,77.83"/>
    </edge>
    <edge id=":n41_7" function="internal">
        <lane id=":n41_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="351.60,68.80 351.60,91.20"/>
    </edge>
    <edge id=":n41_8" function="internal">
        <lane id=":n41_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="351.60,68.80 350.89,73.76"/>
    </edge>
    <edge id=":n41_16" function="internal">
        <lane id=":n41_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="357.20,77.83 361.20,78.40"/>
    </edge>
    <edge id=":n41_17" function="internal">
        <lane id=":n41_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="350.89,73.76 350.80,74.40 348.40,78.40 344.40,80.80 338.80,81.60"/>
    </edge>
    <edge id=":n41_9" function="internal">
        <lane id=":n41_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="338.80,78.40 343.00,77.80 346.00,76.00 347.80,73.00 347.83,72.80"/>
    </edge>
    <edge id=":n41_10" function="internal">
        <lane id=":n41_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="338.80,78.40 361.20,78.40"/>
    </edge>
    <edge id=":n41_11" function="internal">
        <lane id=":n41_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="338.80,78.40 343.76,79.11"/>
    </edge>
    <edge id=":n41_18" function="internal">
        <lane id=":n41_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="347.83,72.80 348.40,68.80"/>
    </edge>
    <edge id=":n41_19" function="internal">
        <lane id=":n41_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="343.76,79.11 344.40,79.20 348.40,81.60 350.80,85.60 351.60,91.20"/>
    </edge>
    <edge id=":n41_c0" function="crossing" crossingEdges="n41ton42 n42ton41">
        <lane id=":n41_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="353.20,89.20 346.80,89.20" outlineShape="353.20,91.20 346.80,91.20 346.58,88.76 346.06,87.20 353.94,87.20 353.42,88.76"/>
    </edge>
    <edge id=":n41_c1" function="crossing" crossingEdges="n41ton51 n51ton41">
        <lane id=":n41_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="359.20,76.80 359.20,83.20" outlineShape="361.20,76.70 361.20,83.30 358.76,83.42 357.20,83.94 357.20,76.06 358.76,76.58"/>
    </edge>
    <edge id=":n41_c2" function="crossing" crossingEdges="n41ton40 n40ton41">
        <lane id=":n41_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="346.80,70.80 353.20,70.80" outlineShape="346.80,68.80 353.20,68.80 353.42,71.24 353.94,72.80 346.06,72.80 346.58,71.24"/>
    </edge>
    <edge id=":n41_c3" function="crossing" crossingEdges="n41ton31 n31ton41">
        <lane id=":n41_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,83.20 340.80,76.80" outlineShape="338.80,83.30 338.80,76.70 341.24,76.58 342.80,76.06 342.80,83.94 341.24,83.42"/>
    </edge>
    <edge id=":n41_w0" function="walkingarea">
        <lane id=":n41_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="338.80,83.20 338.80,85.20 344.80,91.20 346.80,91.20 346.58,88.76 345.91,86.76 344.80,85.20 343.24,84.09 341.24,83.42"/>
    </edge>
    <edge id=":n41_w1" function="walkingarea">
        <lane id=":n41_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="353.20,91.20 355.20,91.20 361.20,85.20 361.20,83.20 358.76,83.42 356.76,84.09 355.20,85.20 354.09,86.76 353.42,88.76"/>
    </edge>
    <edge id=":n41_w2" function="walkingarea">
        <lane id=":n41_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="361.20,76.80 361.20,74.80 355.20,68.80 353.20,68.80 353.42,71.24 354.09,73.24 355.20,74.80 356.76,75.91 358.76,76.58"/>
    </edge>
    <edge id=":n41_w3" function="walkingarea">
        <lane id=":n41_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="346.80,68.80 344.80,68.80 338.80,74.80 338.80,76.80 341.24,76.58 343.24,75.91 344.80,74.80 345.91,73.24 346.58,71.24"/>
    </edge>
    <edge id=":n42_0" function="internal">
        <lane id=":n42_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="361.20,191.60 338.80,191.60"/>
    </edge>
    <edge id=":n42_1" function="internal">
        <lane id=":n42_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="361.20,191.60 356.24,190.89"/>
    </edge>
    <edge id=":n42_6" function="internal">
        <lane id=":n42_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="356.24,190.89 355.60,190.80 351.60,188.40 349.20,184.40 348.40,178.80"/>
    </edge>
    <edge id=":n42_2" function="internal">
        <lane id=":n42_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="351.60,178.80 352.20,183.00 354.00,186.00 357.00,187.80 357.20,187.83"/>
    </edge>
    <edge id=":n42_3" function="internal">
        <lane id=":n42_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="351.60,178.80 350.80,184.40 348.40,188.40 344.40,190.80 342.80,191.03"/>
    </edge>
    <edge id=":n42_7" function="internal">
        <lane id=":n42_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="357.20,187.83 361.20,188.40"/>
    </edge>
    <edge id=":n42_8" function="internal">
        <lane id=":n42_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="342.80,191.03 338.80,191.60"/>
    </edge>
    <edge id=":n42_4" function="internal">
        <lane id=":n42_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="338.80,188.40 343.00,187.80 346.00,186.00 347.80,183.00 347.83,182.80"/>
    </edge>
    <edge id=":n42_5" function="internal">
        <lane id=":n42_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="338.80,188.40 361.20,188.40"/>
    </edge>
    <edge id=":n42_9" function="internal">
        <lane id=":n42_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="347.83,182.80 348.40,178.80"/>
    </edge>
    <edge id=":n42_c0" function="crossing" crossingEdges="n42ton52 n52ton42">
        <lane id=":n42_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="359.20,186.80 359.20,193.20" outlineShape="361.20,186.70 361.20,193.30 357.20,193.20 357.20,186.06 358.76,186.58"/>
    </edge>
    <edge id=":n42_c1" function="crossing" crossingEdges="n42ton41 n41ton42">
        <lane id=":n42_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="346.80,180.80 353.20,180.80" outlineShape="346.80,178.80 353.20,178.80 353.42,181.24 353.94,182.80 346.06,182.80 346.58,181.24"/>
    </edge>
    <edge id=":n42_c2" function="crossing" crossingEdges="n42ton32 n32ton42">
        <lane id=":n42_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,193.20 340.80,186.80" outlineShape="338.80,193.30 338.80,186.70 341.24,186.58 342.80,186.06 342.80,193.20"/>
    </edge>
    <edge id=":n42_w0" function="walkingarea">
        <lane id=":n42_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="342.80,193.20 338.80,193.20 338.80,195.20 361.20,195.20 361.20,193.20 357.20,193.20"/>
    </edge>
    <edge id=":n42_w1" function="walkingarea">
        <lane id=":n42_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="361.20,186.80 361.20,184.80 355.20,178.80 353.20,178.80 353.42,181.24 354.09,183.24 355.20,184.80 356.76,185.91 358.76,186.58"/>
    </edge>
    <edge id=":n42_w2" function="walkingarea">
        <lane id=":n42_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="346.80,178.80 344.80,178.80 338.80,184.80 338.80,186.80 341.24,186.58 343.24,185.91 344.80,184.80 345.91,183.24 346.58,181.24"/>
    </edge>
    <edge id=":n43_0" function="internal">
        <lane id=":n43_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="348.40,271.20 347.80,267.00 346.00,264.00 343.00,262.20 342.80,262.17"/>
    </edge>
    <edge id=":n43_1" function="internal">
        <lane id=":n43_1_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="348.40,271.20 349.20,265.60 351.60,261.60 355.60,259.20 357.20,258.97"/>
    </edge>
    <edge id=":n43_6" function="internal">
        <lane id=":n43_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="342.80,262.17 338.80,261.60"/>
    </edge>
    <edge id=":n43_7" function="internal">
        <lane id=":n43_7_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="357.20,258.97 361.20,258.40"/>
    </edge>
    <edge id=":n43_2" function="internal">
        <lane id=":n43_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="361.20,261.60 357.00,262.20 354.00,264.00 352.20,267.00 352.17,267.20"/>
    </edge>
    <edge id=":n43_3" function="internal">
        <lane id=":n43_3_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="361.20,261.60 338.80,261.60"/>
    </edge>
    <edge id=":n43_8" function="internal">
        <lane id=":n43_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="352.17,267.20 351.60,271.20"/>
    </edge>
    <edge id=":n43_4" function="internal">
        <lane id=":n43_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="338.80,258.40 361.20,258.40"/>
    </edge>
    <edge id=":n43_5" function="internal">
        <lane id=":n43_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="338.80,258.40 343.76,259.11"/>
    </edge>
    <edge id=":n43_9" function="internal">
        <lane id=":n43_9_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="343.76,259.11 344.40,259.20 348.40,261.60 350.80,265.60 351.60,271.20"/>
    </edge>
    <edge id=":n43_c0" function="crossing" crossingEdges="n43ton44 n44ton43">
        <lane id=":n43_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="353.20,269.20 346.80,269.20" outlineShape="353.20,271.20 346.80,271.20 346.58,268.76 346.06,267.20 353.94,267.20 353.42,268.76"/>
    </edge>
    <edge id=":n43_c1" function="crossing" crossingEdges="n43ton53 n53ton43">
        <lane id=":n43_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="359.20,256.80 359.20,263.20" outlineShape="361.20,256.80 361.20,263.20 358.76,263.42 357.20,263.94 357.20,256.80"/>
    </edge>
    <edge id=":n43_c2" function="crossing" crossingEdges="n43ton33 n33ton43">
        <lane id=":n43_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,263.20 340.80,256.80" outlineShape="338.80,263.20 338.80,256.80 342.80,256.80 342.80,263.94 341.24,263.42"/>
    </edge>
    <edge id=":n43_w0" function="walkingarea">
        <lane id=":n43_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="338.80,263.20 338.80,265.20 344.80,271.20 346.80,271.20 346.58,268.76 345.91,266.76 344.80,265.20 343.24,264.09 341.24,263.42"/>
    </edge>
    <edge id=":n43_w1" function="walkingarea">
        <lane id=":n43_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="353.20,271.20 355.20,271.20 361.20,265.20 361.20,263.20 358.76,263.42 356.76,264.09 355.20,265.20 354.09,266.76 353.42,268.76"/>
    </edge>
    <edge id=":n43_w2" function="walkingarea">
        <lane id=":n43_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="357.20,256.80 361.20,256.80 361.20,254.80 338.80,254.80 338.80,256.80 342.80,256.80"/>
    </edge>
    <edge id=":n44_0" function="internal">
        <lane id=":n44_0_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="361.20,341.60 338.80,341.60"/>
    </edge>
    <edge id=":n44_1" function="internal">
        <lane id=":n44_1_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="361.20,341.60 356.24,340.89"/>
    </edge>
    <edge id=":n44_6" function="internal">
        <lane id=":n44_6_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="356.24,340.89 355.60,340.80 351.60,338.40 349.20,334.40 348.40,328.80"/>
    </edge>
    <edge id=":n44_2" function="internal">
        <lane id=":n44_2_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="351.60,328.80 352.20,333.00 354.00,336.00 357.00,337.80 357.20,337.83"/>
    </edge>
    <edge id=":n44_3" function="internal">
        <lane id=":n44_3_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="351.60,328.80 350.80,334.40 348.40,338.40 344.40,340.80 342.80,341.03"/>
    </edge>
    <edge id=":n44_7" function="internal">
        <lane id=":n44_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="357.20,337.83 361.20,338.40"/>
    </edge>
    <edge id=":n44_8" function="internal">
        <lane id=":n44_8_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="342.80,341.03 338.80,341.60"/>
    </edge>
    <edge id=":n44_4" function="internal">
        <lane id=":n44_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="338.80,338.40 343.00,337.80 346.00,336.00 347.80,333.00 347.83,332.80"/>
    </edge>
    <edge id=":n44_5" function="internal">
        <lane id=":n44_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="338.80,338.40 361.20,338.40"/>
    </edge>
    <edge id=":n44_9" function="internal">
        <lane id=":n44_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="347.83,332.80 348.40,328.80"/>
    </edge>
    <edge id=":n44_c0" function="crossing" crossingEdges="n44ton53 n53ton44">
        <lane id=":n44_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="359.20,336.80 359.20,343.20" outlineShape="361.20,336.80 361.20,343.20 357.20,343.20 357.20,336.06 358.76,336.58"/>
    </edge>
    <edge id=":n44_c1" function="crossing" crossingEdges="n44ton43 n43ton44">
        <lane id=":n44_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="346.80,330.80 353.20,330.80" outlineShape="346.80,328.80 353.20,328.80 353.42,331.24 353.94,332.80 346.06,332.80 346.58,331.24"/>
    </edge>
    <edge id=":n44_c2" function="crossing" crossingEdges="n44ton34 n34ton44">
        <lane id=":n44_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="340.80,343.20 340.80,336.80" outlineShape="338.80,343.20 338.80,336.80 341.24,336.58 342.80,336.06 342.80,343.20"/>
    </edge>
    <edge id=":n44_w0" function="walkingarea">
        <lane id=":n44_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="342.80,343.20 338.80,343.20 338.80,345.20 361.20,345.20 361.20,343.20 357.20,343.20"/>
    </edge>
    <edge id=":n44_w1" function="walkingarea">
        <lane id=":n44_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="361.20,336.80 361.20,334.80 355.20,328.80 353.20,328.80 353.42,331.24 354.09,333.24 355.20,334.80 356.76,335.91 358.76,336.58"/>
    </edge>
    <edge id=":n44_w2" function="walkingarea">
        <lane id=":n44_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="346.80,328.80 344.80,328.80 338.80,334.80 338.80,336.80 341.24,336.58 343.24,335.91 344.80,334.80 345.91,333.24 346.58,331.24"/>
    </edge>
    <edge id=":n51_0" function="internal">
        <lane id=":n51_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="438.40,91.20 437.80,87.00 436.00,84.00 433.00,82.20 432.80,82.17"/>
    </edge>
    <edge id=":n51_1" function="internal">
        <lane id=":n51_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="438.40,91.20 438.40,68.80"/>
    </edge>
    <edge id=":n51_6" function="internal">
        <lane id=":n51_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="432.80,82.17 428.80,81.60"/>
    </edge>
    <edge id=":n51_2" function="internal">
        <lane id=":n51_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="441.60,68.80 441.60,91.20"/>
    </edge>
    <edge id=":n51_3" function="internal">
        <lane id=":n51_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="441.60,68.80 440.89,73.76"/>
    </edge>
    <edge id=":n51_7" function="internal">
        <lane id=":n51_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="440.89,73.76 440.80,74.40 438.40,78.40 434.40,80.80 428.80,81.60"/>
    </edge>
    <edge id=":n51_4" function="internal">
        <lane id=":n51_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="428.80,78.40 433.00,77.80 436.00,76.00 437.80,73.00 437.83,72.80"/>
    </edge>
    <edge id=":n51_5" function="internal">
        <lane id=":n51_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="428.80,78.40 434.40,79.20 438.40,81.60 440.80,85.60 441.03,87.20"/>
    </edge>
    <edge id=":n51_8" function="internal">
        <lane id=":n51_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="437.83,72.80 438.40,68.80"/>
    </edge>
    <edge id=":n51_9" function="internal">
        <lane id=":n51_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="441.03,87.20 441.60,91.20"/>
    </edge>
    <edge id=":n51_c0" function="crossing" crossingEdges="n51ton52 n52ton51">
        <lane id=":n51_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,89.20 436.80,89.20" outlineShape="443.20,91.20 436.80,91.20 436.58,88.76 436.06,87.20 443.20,87.20"/>
    </edge>
    <edge id=":n51_c1" function="crossing" crossingEdges="n51ton40 n40ton51">
        <lane id=":n51_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,70.80 443.20,70.80" outlineShape="436.80,68.80 443.20,68.80 443.20,72.80 436.06,72.80 436.58,71.24"/>
    </edge>
    <edge id=":n51_c2" function="crossing" crossingEdges="n51ton41 n41ton51">
        <lane id=":n51_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.80,83.20 430.80,76.80" outlineShape="428.80,83.30 428.80,76.70 431.24,76.58 432.80,76.06 432.80,83.94 431.24,83.42"/>
    </edge>
    <edge id=":n51_w0" function="walkingarea">
        <lane id=":n51_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="428.80,83.20 428.80,85.20 434.80,91.20 436.80,91.20 436.58,88.76 435.91,86.76 434.80,85.20 433.24,84.09 431.24,83.42"/>
    </edge>
    <edge id=":n51_w1" function="walkingarea">
        <lane id=":n51_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="443.20,87.20 443.20,91.20 445.20,91.20 445.20,68.80 443.20,68.80 443.20,72.80"/>
    </edge>
    <edge id=":n51_w2" function="walkingarea">
        <lane id=":n51_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="436.80,68.80 434.80,68.80 428.80,74.80 428.80,76.80 431.24,76.58 433.24,75.91 434.80,74.80 435.91,73.24 436.58,71.24"/>
    </edge>
    <edge id=":n52_0" function="internal">
        <lane id=":n52_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="438.40,201.20 437.80,197.00 436.00,194.00 433.00,192.20 432.80,192.17"/>
    </edge>
    <edge id=":n52_1" function="internal">
        <lane id=":n52_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="438.40,201.20 438.40,178.80"/>
    </edge>
    <edge id=":n52_6" function="internal">
        <lane id=":n52_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="432.80,192.17 428.80,191.60"/>
    </edge>
    <edge id=":n52_2" function="internal">
        <lane id=":n52_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="441.60,178.80 441.60,201.20"/>
    </edge>
    <edge id=":n52_3" function="internal">
        <lane id=":n52_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="441.60,178.80 440.89,183.76"/>
    </edge>
    <edge id=":n52_7" function="internal">
        <lane id=":n52_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="440.89,183.76 440.80,184.40 438.40,188.40 434.40,190.80 428.80,191.60"/>
    </edge>
    <edge id=":n52_4" function="internal">
        <lane id=":n52_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="428.80,188.40 433.00,187.80 436.00,186.00 437.80,183.00 437.83,182.80"/>
    </edge>
    <edge id=":n52_5" function="internal">
        <lane id=":n52_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="428.80,188.40 434.40,189.20 438.40,191.60 440.80,195.60 441.03,197.20"/>
    </edge>
    <edge id=":n52_8" function="internal">
        <lane id=":n52_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="437.83,182.80 438.40,178.80"/>
    </edge>
    <edge id=":n52_9" function="internal">
        <lane id=":n52_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="441.03,197.20 441.60,201.20"/>
    </edge>
    <edge id=":n52_c0" function="crossing" crossingEdges="n52ton53 n53ton52">
        <lane id=":n52_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,199.20 436.80,199.20" outlineShape="443.20,201.20 436.80,201.20 436.58,198.76 436.06,197.20 443.20,197.20"/>
    </edge>
    <edge id=":n52_c1" function="crossing" crossingEdges="n52ton51 n51ton52">
        <lane id=":n52_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,180.80 443.20,180.80" outlineShape="436.80,178.80 443.20,178.80 443.20,182.80 436.06,182.80 436.58,181.24"/>
    </edge>
    <edge id=":n52_c2" function="crossing" crossingEdges="n52ton42 n42ton52">
        <lane id=":n52_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.80,193.20 430.80,186.80" outlineShape="428.80,193.30 428.80,186.70 431.24,186.58 432.80,186.06 432.80,193.94 431.24,193.42"/>
    </edge>
    <edge id=":n52_w0" function="walkingarea">
        <lane id=":n52_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="428.80,193.20 428.80,195.20 434.80,201.20 436.80,201.20 436.58,198.76 435.91,196.76 434.80,195.20 433.24,194.09 431.24,193.42"/>
    </edge>
    <edge id=":n52_w1" function="walkingarea">
        <lane id=":n52_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="443.20,197.20 443.20,201.20 445.20,201.20 445.20,178.80 443.20,178.80 443.20,182.80"/>
    </edge>
    <edge id=":n52_w2" function="walkingarea">
        <lane id=":n52_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="436.80,178.80 434.80,178.80 428.80,184.80 428.80,186.80 431.24,186.58 433.24,185.91 434.80,184.80 435.91,183.24 436.58,181.24"/>
    </edge>
    <edge id=":n53_0" function="internal">
        <lane id=":n53_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="438.40,271.20 437.80,267.00 436.00,264.00 433.00,262.20 432.80,262.17"/>
    </edge>
    <edge id=":n53_1" function="internal">
        <lane id=":n53_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="438.40,271.20 438.40,248.80"/>
    </edge>
    <edge id=":n53_6" function="internal">
        <lane id=":n53_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="432.80,262.17 428.80,261.60"/>
    </edge>
    <edge id=":n53_2" function="internal">
        <lane id=":n53_2_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="441.60,248.80 441.60,271.20"/>
    </edge>
    <edge id=":n53_3" function="internal">
        <lane id=":n53_3_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="441.60,248.80 440.89,253.76"/>
    </edge>
    <edge id=":n53_7" function="internal">
        <lane id=":n53_7_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="440.89,253.76 440.80,254.40 438.40,258.40 434.40,260.80 428.80,261.60"/>
    </edge>
    <edge id=":n53_4" function="internal">
        <lane id=":n53_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="428.80,258.40 433.00,257.80 436.00,256.00 437.80,253.00 437.83,252.80"/>
    </edge>
    <edge id=":n53_5" function="internal">
        <lane id=":n53_5_0" index="0" disallow="pedestrian" speed="9.55" length="16.60" shape="428.80,258.40 434.40,259.20 438.40,261.60 440.80,265.60 441.03,267.20"/>
    </edge>
    <edge id=":n53_8" function="internal">
        <lane id=":n53_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="437.83,252.80 438.40,248.80"/>
    </edge>
    <edge id=":n53_9" function="internal">
        <lane id=":n53_9_0" index="0" disallow="pedestrian" speed="9.55" length="4.04" shape="441.03,267.20 441.60,271.20"/>
    </edge>
    <edge id=":n53_c0" function="crossing" crossingEdges="n53ton44 n44ton53">
        <lane id=":n53_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.20,269.20 436.80,269.20" outlineShape="443.20,271.20 436.80,271.20 436.58,268.76 436.06,267.20 443.20,267.20"/>
    </edge>
    <edge id=":n53_c1" function="crossing" crossingEdges="n53ton52 n52ton53">
        <lane id=":n53_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.80,250.80 443.20,250.80" outlineShape="436.80,248.80 443.20,248.80 443.20,252.80 436.06,252.80 436.58,251.24"/>
    </edge>
    <edge id=":n53_c2" function="crossing" crossingEdges="n53ton43 n43ton53">
        <lane id=":n53_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="430.80,263.20 430.80,256.80" outlineShape="428.80,263.20 428.80,256.80 431.24,256.58 432.80,256.06 432.80,263.94 431.24,263.42"/>
    </edge>
    <edge id=":n53_w0" function="walkingarea">
        <lane id=":n53_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="428.80,263.20 428.80,265.20 434.80,271.20 436.80,271.20 436.58,268.76 435.91,266.76 434.80,265.20 433.24,264.09 431.24,263.42"/>
    </edge>
    <edge id=":n53_w1" function="walkingarea">
        <lane id=":n53_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.35" width="4.00" shape="443.20,267.20 443.20,271.20 445.20,271.20 445.20,248.80 443.20,248.80 443.20,252.80"/>
    </edge>
    <edge id=":n53_w2" function="walkingarea">
        <lane id=":n53_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="436.80,248.80 434.80,248.80 428.80,254.80 428.80,256.80 431.24,256.58 433.24,255.91 434.80,254.80 435.91,253.24 436.58,251.24"/>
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
    <edge id="n02ton03" from="n02" to="n03" priority="-1">
        <lane id="n02ton03_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="4.20,201.20 4.20,248.80"/>
        <lane id="n02ton03_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="1.60,201.20 1.60,248.80"/>
    </edge>
    <edge id="n02ton12" from="n02" to="n12" priority="-1">
        <lane id="n02ton12_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="11.20,185.80 78.80,185.80"/>
        <lane id="n02ton12_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="11.20,188.40 78.80,188.40"/>
    </edge>
    <edge id="n03ton02" from="n03" to="n02" priority="-1">
        <lane id="n03ton02_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="-4.20,248.80 -4.20,201.20"/>
        <lane id="n03ton02_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="-1.60,248.80 -1.60,201.20"/>
    </edge>
    <edge id="n03ton13" from="n03" to="n13" priority="-1">
        <lane id="n03ton13_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="11.20,255.80 78.80,255.80"/>
        <lane id="n03ton13_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="11.20,258.40 78.80,258.40"/>
    </edge>
    <edge id="n03ton14" from="n03" to="n14" priority="-1" shape="0.00,260.00 0.00,325.00 0.29,327.93 1.14,330.74 2.53,333.33 4.39,335.61 6.67,337.47 9.26,338.86 12.07,339.71 15.00,340.00 90.00,340.00">
        <lane id="n03ton14_0" index="0" allow="pedestrian" speed="11.11" length="136.56" width="2.00" shape="4.20,271.20 4.20,324.79 4.43,327.11 5.04,329.12 6.04,330.99 7.38,332.62 9.01,333.96 10.88,334.96 12.89,335.57 15.21,335.80 78.80,335.80"/>
        <lane id="n03ton14_1" index="1" disallow="pedestrian" speed="11.11" length="136.56" shape="1.60,271.20 1.60,324.92 1.87,327.62 2.63,330.12 3.87,332.44 5.53,334.47 7.56,336.13 9.88,337.37 12.38,338.13 15.08,338.40 78.80,338.40"/>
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
    <edge id="n12ton22" from="n12" to="n22" priority="-1">
        <lane id="n12ton22_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="101.20,185.80 158.80,185.80"/>
        <lane id="n12ton22_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="101.20,188.40 158.80,188.40"/>
    </edge>
    <edge id="n13ton03" from="n13" to="n03" priority="-1">
        <lane id="n13ton03_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="78.80,264.20 11.20,264.20"/>
        <lane id="n13ton03_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="78.80,261.60 11.20,261.60"/>
    </edge>
    <edge id="n13ton12" from="n13" to="n12" priority="-1">
        <lane id="n13ton12_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="85.80,248.80 85.80,201.20"/>
        <lane id="n13ton12_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="88.40,248.80 88.40,201.20"/>
    </edge>
    <edge id="n13ton14" from="n13" to="n14" priority="-1">
        <lane id="n13ton14_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="94.20,271.20 94.20,328.80"/>
        <lane id="n13ton14_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="91.60,271.20 91.60,328.80"/>
    </edge>
    <edge id="n14ton03" from="n14" to="n03" priority="-1" shape="90.00,340.00 15.00,340.00 12.07,339.71 9.26,338.86 6.67,337.47 4.39,335.61 2.53,333.33 1.14,330.74 0.29,327.93 0.00,325.00 0.00,260.00">
        <lane id="n14ton03_0" index="0" allow="pedestrian" speed="11.11" length="145.69" width="2.00" shape="78.80,344.20 14.79,344.20 11.25,343.85 7.64,342.76 4.33,340.98 1.40,338.60 -0.98,335.67 -2.76,332.36 -3.85,328.75 -4.20,325.21 -4.20,271.20"/>
        <lane id="n14ton03_1" index="1" disallow="pedestrian" speed="11.11" length="145.69" shape="78.80,341.60 14.92,341.60 11.76,341.29 8.64,340.35 5.78,338.81 3.25,336.75 1.19,334.22 -0.35,331.36 -1.29,328.24 -1.60,325.08 -1.60,271.20"/>
    </edge>
    <edge id="n14ton13" from="n14" to="n13" priority="-1">
        <lane id="n14ton13_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="85.80,328.80 85.80,271.20"/>
        <lane id="n14ton13_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="88.40,328.80 88.40,271.20"/>
    </edge>
    <edge id="n14ton24" from="n14" to="n24" priority="-1">
        <lane id="n14ton24_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="101.20,335.80 158.80,335.80"/>
        <lane id="n14ton24_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="101.20,338.40 158.80,338.40"/>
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
    <edge id="n22ton12" from="n22" to="n12" priority="-1">
        <lane id="n22ton12_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="158.80,194.20 101.20,194.20"/>
        <lane id="n22ton12_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="158.80,191.60 101.20,191.60"/>
    </edge>
    <edge id="n22ton23" from="n22" to="n23" priority="-1">
        <lane id="n22ton23_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="174.20,201.20 174.20,248.80"/>
        <lane id="n22ton23_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="171.60,201.20 171.60,248.80"/>
    </edge>
    <edge id="n22ton32" from="n22" to="n32" priority="-1">
        <lane id="n22ton32_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="181.20,185.80 268.80,185.80"/>
        <lane id="n22ton32_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="181.20,188.40 268.80,188.40"/>
    </edge>
    <edge id="n23ton22" from="n23" to="n22" priority="-1">
        <lane id="n23ton22_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="165.80,248.80 165.80,201.20"/>
        <lane id="n23ton22_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="168.40,248.80 168.40,201.20"/>
    </edge>
    <edge id="n23ton24" from="n23" to="n24" priority="-1">
        <lane id="n23ton24_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="174.20,271.20 174.20,328.80"/>
        <lane id="n23ton24_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="171.60,271.20 171.60,328.80"/>
    </edge>
    <edge id="n23ton33" from="n23" to="n33" priority="-1">
        <lane id="n23ton33_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="181.20,255.80 268.80,255.80"/>
        <lane id="n23ton33_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="181.20,258.40 268.80,258.40"/>
    </edge>
    <edge id="n24ton14" from="n24" to="n14" priority="-1">
        <lane id="n24ton14_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="158.80,344.20 101.20,344.20"/>
        <lane id="n24ton14_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="158.80,341.60 101.20,341.60"/>
    </edge>
    <edge id="n24ton23" from="n24" to="n23" priority="-1">
        <lane id="n24ton23_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="165.80,328.80 165.80,271.20"/>
        <lane id="n24ton23_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="168.40,328.80 168.40,271.20"/>
    </edge>
    <edge id="n24ton34" from="n24" to="n34" priority="-1">
        <lane id="n24ton34_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="181.20,335.80 268.80,335.80"/>
        <lane id="n24ton34_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="181.20,338.40 268.80,338.40"/>
    </edge>
    <edge id="n30ton20" from="n30" to="n20" priority="-1">
        <lane id="n30ton20_0" index="0" allow="pedestrian" speed="11.11" length="96.80" width="2.00" shape="278.00,4.20 181.20,4.20"/>
        <lane id="n30ton20_1" index="1" disallow="pedestrian" speed="11.11" length="96.80" shape="278.00,1.60 181.20,1.60"/>
    </edge>
    <edge id="n30ton40" from="n30" to="n40" priority="-1">
        <lane id="n30ton40_0" index="0" allow="pedestrian" speed="11.11" length="56.80" width="2.00" shape="282.00,-4.20 338.80,-4.20"/>
        <lane id="n30ton40_1" index="1" disallow="pedestrian" speed="11.11" length="56.80" shape="282.00,-1.60 338.80,-1.60"/>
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
        <lane id="n32ton22_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="268.80,194.20 181.20,194.20"/>
        <lane id="n32ton22_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="268.80,191.60 181.20,191.60"/>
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
    <edge id="n33ton34" from="n33" to="n34" priority="-1">
        <lane id="n33ton34_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="284.20,271.20 284.20,328.80"/>
        <lane id="n33ton34_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="281.60,271.20 281.60,328.80"/>
    </edge>
    <edge id="n33ton43" from="n33" to="n43" priority="-1">
        <lane id="n33ton43_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="291.20,255.80 338.80,255.80"/>
        <lane id="n33ton43_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="291.20,258.40 338.80,258.40"/>
    </edge>
    <edge id="n34ton24" from="n34" to="n24" priority="-1">
        <lane id="n34ton24_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="268.80,344.20 181.20,344.20"/>
        <lane id="n34ton24_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="268.80,341.60 181.20,341.60"/>
    </edge>
    <edge id="n34ton33" from="n34" to="n33" priority="-1">
        <lane id="n34ton33_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="275.80,328.80 275.80,271.20"/>
        <lane id="n34ton33_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="278.40,328.80 278.40,271.20"/>
    </edge>
    <edge id="n34ton44" from="n34" to="n44" priority="-1">
        <lane id="n34ton44_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="291.20,335.80 338.80,335.80"/>
        <lane id="n34ton44_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="291.20,338.40 338.80,338.40"/>
    </edge>
    <edge id="n40ton30" from="n40" to="n30" priority="-1">
        <lane id="n40ton30_0" index="0" allow="pedestrian" speed="11.11" length="56.80" width="2.00" shape="338.80,4.20 282.00,4.20"/>
        <lane id="n40ton30_1" index="1" disallow="pedestrian" speed="11.11" length="56.80" shape="338.80,1.60 282.00,1.60"/>
    </edge>
    <edge id="n40ton41" from="n40" to="n41" priority="-1">
        <lane id="n40ton41_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="354.20,11.20 354.20,68.80"/>
        <lane id="n40ton41_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="351.60,11.20 351.60,68.80"/>
    </edge>
    <edge id="n40ton51" from="n40" to="n51" priority="-1" shape="350.00,0.00 425.00,0.00 427.93,0.29 430.74,1.14 433.33,2.53 435.61,4.39 437.47,6.67 438.86,9.26 439.71,12.07 440.00,15.00 440.00,80.00">
        <lane id="n40ton51_0" index="0" allow="pedestrian" speed="11.11" length="145.69" width="2.00" shape="361.20,-4.20 425.21,-4.20 428.75,-3.85 432.36,-2.76 435.67,-0.98 438.60,1.40 440.98,4.33 442.76,7.64 443.85,11.25 444.20,14.79 444.20,68.80"/>
        <lane id="n40ton51_1" index="1" disallow="pedestrian" speed="11.11" length="145.69" shape="361.20,-1.60 425.08,-1.60 428.24,-1.29 431.36,-0.35 434.22,1.19 436.75,3.25 438.81,5.78 440.35,8.64 441.29,11.76 441.60,14.92 441.60,68.80"/>
    </edge>
    <edge id="n41ton31" from="n41" to="n31" priority="-1">
        <lane id="n41ton31_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="338.80,84.20 291.20,84.20"/>
        <lane id="n41ton31_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="338.80,81.60 291.20,81.60"/>
    </edge>
    <edge id="n41ton40" from="n41" to="n40" priority="-1">
        <lane id="n41ton40_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="345.80,68.80 345.80,11.20"/>
        <lane id="n41ton40_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="348.40,68.80 348.40,11.20"/>
    </edge>
    <edge id="n41ton42" from="n41" to="n42" priority="-1">
        <lane id="n41ton42_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="354.20,91.20 354.20,178.80"/>
        <lane id="n41ton42_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="351.60,91.20 351.60,178.80"/>
    </edge>
    <edge id="n41ton51" from="n41" to="n51" priority="-1">
        <lane id="n41ton51_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="361.20,75.80 428.80,75.80"/>
        <lane id="n41ton51_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="361.20,78.40 428.80,78.40"/>
    </edge>
    <edge id="n42ton32" from="n42" to="n32" priority="-1">
        <lane id="n42ton32_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="338.80,194.20 291.20,194.20"/>
        <lane id="n42ton32_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="338.80,191.60 291.20,191.60"/>
    </edge>
    <edge id="n42ton41" from="n42" to="n41" priority="-1">
        <lane id="n42ton41_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="345.80,178.80 345.80,91.20"/>
        <lane id="n42ton41_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="348.40,178.80 348.40,91.20"/>
    </edge>
    <edge id="n42ton52" from="n42" to="n52" priority="-1">
        <lane id="n42ton52_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="361.20,185.80 428.80,185.80"/>
        <lane id="n42ton52_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="361.20,188.40 428.80,188.40"/>
    </edge>
    <edge id="n43ton33" from="n43" to="n33" priority="-1">
        <lane id="n43ton33_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="338.80,264.20 291.20,264.20"/>
        <lane id="n43ton33_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="338.80,261.60 291.20,261.60"/>
    </edge>
    <edge id="n43ton44" from="n43" to="n44" priority="-1">
        <lane id="n43ton44_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="354.20,271.20 354.20,328.80"/>
        <lane id="n43ton44_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="351.60,271.20 351.60,328.80"/>
    </edge>
    <edge id="n43ton53" from="n43" to="n53" priority="-1">
        <lane id="n43ton53_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="361.20,255.80 428.80,255.80"/>
        <lane id="n43ton53_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="361.20,258.40 428.80,258.40"/>
    </edge>
    <edge id="n44ton34" from="n44" to="n34" priority="-1">
        <lane id="n44ton34_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="338.80,344.20 291.20,344.20"/>
        <lane id="n44ton34_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="338.80,341.60 291.20,341.60"/>
    </edge>
    <edge id="n44ton43" from="n44" to="n43" priority="-1">
        <lane id="n44ton43_0" index="0" allow="pedestrian" speed="11.11" length="57.60" width="2.00" shape="345.80,328.80 345.80,271.20"/>
        <lane id="n44ton43_1" index="1" disallow="pedestrian" speed="11.11" length="57.60" shape="348.40,328.80 348.40,271.20"/>
    </edge>
    <edge id="n44ton53" from="n44" to="n53" priority="-1" shape="350.00,340.00 425.00,340.00 427.93,339.71 430.74,338.86 433.33,337.47 435.61,335.61 437.47,333.33 438.86,330.74 439.71,327.93 440.00,325.00 440.00,260.00">
        <lane id="n44ton53_0" index="0" allow="pedestrian" speed="11.11" length="136.56" width="2.00" shape="361.20,335.80 424.79,335.80 427.11,335.57 429.12,334.96 430.99,333.96 432.62,332.62 433.96,330.99 434.96,329.12 435.57,327.11 435.80,324.79 435.80,271.20"/>
        <lane id="n44ton53_1" index="1" disallow="pedestrian" speed="11.11" length="136.56" shape="361.20,338.40 424.92,338.40 427.62,338.13 430.12,337.37 432.44,336.13 434.47,334.47 436.13,332.44 437.37,330.12 438.13,327.62 438.40,324.92 438.40,271.20"/>
    </edge>
    <edge id="n51ton40" from="n51" to="n40" priority="-1" shape="440.00,80.00 440.00,15.00 439.71,12.07 438.86,9.26 437.47,6.67 435.61,4.39 433.33,2.53 430.74,1.14 427.93,0.29 425.00,0.00 350.00,0.00">
        <lane id="n51ton40_0" index="0" allow="pedestrian" speed="11.11" length="136.56" width="2.00" shape="435.80,68.80 435.80,15.21 435.57,12.89 434.96,10.88 433.96,9.01 432.62,7.38 430.99,6.04 429.12,5.04 427.11,4.43 424.79,4.20 361.20,4.20"/>
        <lane id="n51ton40_1" index="1" disallow="pedestrian" speed="11.11" length="136.56" shape="438.40,68.80 438.40,15.08 438.13,12.38 437.37,9.88 436.13,7.56 434.47,5.53 432.44,3.87 430.12,2.63 427.62,1.87 424.92,1.60 361.20,1.60"/>
    </edge>
    <edge id="n51ton41" from="n51" to="n41" priority="-1">
        <lane id="n51ton41_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="428.80,84.20 361.20,84.20"/>
        <lane id="n51ton41_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="428.80,81.60 361.20,81.60"/>
    </edge>
    <edge id="n51ton52" from="n51" to="n52" priority="-1">
        <lane id="n51ton52_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="444.20,91.20 444.20,178.80"/>
        <lane id="n51ton52_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="441.60,91.20 441.60,178.80"/>
    </edge>
    <edge id="n52ton42" from="n52" to="n42" priority="-1">
        <lane id="n52ton42_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="428.80,194.20 361.20,194.20"/>
        <lane id="n52ton42_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="428.80,191.60 361.20,191.60"/>
    </edge>
    <edge id="n52ton51" from="n52" to="n51" priority="-1">
        <lane id="n52ton51_0" index="0" allow="pedestrian" speed="11.11" length="87.60" width="2.00" shape="435.80,178.80 435.80,91.20"/>
        <lane id="n52ton51_1" index="1" disallow="pedestrian" speed="11.11" length="87.60" shape="438.40,178.80 438.40,91.20"/>
    </edge>
    <edge id="n52ton53" from="n52" to="n53" priority="-1">
        <lane id="n52ton53_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="444.20,201.20 444.20,248.80"/>
        <lane id="n52ton53_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="441.60,201.20 441.60,248.80"/>
    </edge>
    <edge id="n53ton43" from="n53" to="n43" priority="-1">
        <lane id="n53ton43_0" index="0" allow="pedestrian" speed="11.11" length="67.60" width="2.00" shape="428.80,264.20 361.20,264.20"/>
        <lane id="n53ton43_1" index="1" disallow="pedestrian" speed="11.11" length="67.60" shape="428.80,261.60 361.20,261.60"/>
    </edge>
    <edge id="n53ton44" from="n53" to="n44" priority="-1" shape="440.00,260.00 440.00,325.00 439.71,327.93 438.86,330.74 437.47,333.33 435.61,335.61 433.33,337.47 430.74,338.86 427.93,339.71 425.00,340.00 350.00,340.00">
        <lane id="n53ton44_0" index="0" allow="pedestrian" speed="11.11" length="145.69" width="2.00" shape="444.20,271.20 444.20,325.21 443.85,328.75 442.76,332.36 440.98,335.67 438.60,338.60 435.67,340.98 432.36,342.76 428.75,343.85 425.21,344.20 361.20,344.20"/>
        <lane id="n53ton44_1" index="1" disallow="pedestrian" speed="11.11" length="145.69" shape="441.60,271.20 441.60,325.08 441.29,328.24 440.35,331.36 438.81,334.22 436.75,336.75 434.22,338.81 431.36,340.35 428.24,341.29 425.08,341.60 361.20,341.60"/>
    </edge>
    <edge id="n53ton52" from="n53" to="n52" priority="-1">
        <lane id="n53ton52_0" index="0" allow="pedestrian" speed="11.11" length="47.60" width="2.00" shape="435.80,248.80 435.80,201.20"/>
        <lane id="n53ton52_1" index="1" disallow="pedestrian" speed="11.11" length="47.60" shape="438.40,248.80 438.40,201.20"/>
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
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="n14" type="static" programID="0" offset="0">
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
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n23" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n24" type="static" programID="0" offset="0">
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
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="n34" type="static" programID="0" offset="0">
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
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="n43" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="n44" type="static" programID="0" offset="0">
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
    <junction id="n02" type="traffic_light" x="0.00" y="190.00" incLanes="n03ton02_0 n03ton02_1 n12ton02_0 n12ton02_1 n01ton02_0 n01ton02_1 :n02_w1_0 :n02_w2_0 :n02_w0_0" intLanes=":n02_0_0 :n02_6_0 :n02_7_0 :n02_8_0 :n02_9_0 :n02_5_0 :n02_c0_0 :n02_c1_0 :n02_c2_0" shape="-5.20,201.20 5.20,201.20 5.87,197.87 6.70,196.70 7.87,195.87 9.37,195.37 11.20,195.20 11.20,184.80 7.87,184.13 6.70,183.30 5.87,182.13 5.37,180.63 5.20,178.80 -5.20,178.80" radius="6.00">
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
    <junction id="n03" type="traffic_light" x="0.00" y="260.00" incLanes="n14ton03_0 n14ton03_1 n13ton03_0 n13ton03_1 n02ton03_0 n02ton03_1 :n03_w1_0 :n03_w2_0 :n03_w0_0" intLanes=":n03_0_0 :n03_6_0 :n03_7_0 :n03_8_0 :n03_9_0 :n03_5_0 :n03_c0_0 :n03_c1_0 :n03_c2_0" shape="-5.20,271.20 5.20,271.20 5.87,267.87 6.70,266.70 7.87,265.87 9.37,265.37 11.20,265.20 11.20,254.80 7.87,254.13 6.70,253.30 5.87,252.13 5.37,250.63 5.20,248.80 -5.20,248.80" radius="6.00">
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
    <junction id="n12" type="traffic_light" x="90.00" y="190.00" incLanes="n13ton12_0 n13ton12_1 n22ton12_0 n22ton12_1 n11ton12_0 n11ton12_1 n02ton12_0 n02ton12_1 :n12_w1_0 :n12_w2_0 :n12_w3_0 :n12_w0_0" intLanes=":n12_12_0 :n12_1_0 :n12_13_0 :n12_14_0 :n12_4_0 :n12_15_0 :n12_16_0 :n12_7_0 :n12_17_0 :n12_18_0 :n12_10_0 :n12_19_0 :n12_c0_0 :n12_c1_0 :n12_c2_0 :n12_c3_0" shape="84.80,201.20 95.20,201.20 95.87,197.87 96.70,196.70 97.87,195.87 99.37,195.37 101.20,195.20 101.20,184.80 97.87,184.13 96.70,183.30 95.87,182.13 95.37,180.63 95.20,178.80 84.80,178.80 84.13,182.13 83.30,183.30 82.13,184.13 80.63,184.63 78.80,184.80 78.80,195.20 82.13,195.87 83.30,196.70 84.13,197.87 84.63,199.37" radius="6.00">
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
    <junction id="n13" type="traffic_light" x="90.00" y="260.00" incLanes="n14ton13_0 n14ton13_1 n12ton13_0 n12ton13_1 n03ton13_0 n03ton13_1 :n13_w1_0 :n13_w2_0 :n13_w0_0" intLanes=":n13_6_0 :n13_1_0 :n13_2_0 :n13_7_0 :n13_8_0 :n13_9_0 :n13_c0_0 :n13_c1_0 :n13_c2_0" shape="84.80,271.20 95.20,271.20 95.20,248.80 84.80,248.80 84.13,252.13 83.30,253.30 82.13,254.13 80.63,254.63 78.80,254.80 78.80,265.20 82.13,265.87 83.30,266.70 84.13,267.87 84.63,269.37" radius="6.00">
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
    <junction id="n14" type="traffic_light" x="90.00" y="340.00" incLanes="n24ton14_0 n24ton14_1 n13ton14_0 n13ton14_1 n03ton14_0 n03ton14_1 :n14_w1_0 :n14_w2_0 :n14_w0_0" intLanes=":n14_0_0 :n14_6_0 :n14_7_0 :n14_8_0 :n14_9_0 :n14_5_0 :n14_c0_0 :n14_c1_0 :n14_c2_0" shape="101.20,345.20 101.20,334.80 97.87,334.13 96.70,333.30 95.87,332.13 95.37,330.63 95.20,328.80 84.80,328.80 84.13,332.13 83.30,333.30 82.13,334.13 80.63,334.63 78.80,334.80 78.80,345.20" radius="6.00">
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
    <junction id="n22" type="traffic_light" x="170.00" y="190.00" incLanes="n23ton22_0 n23ton22_1 n32ton22_0 n32ton22_1 n12ton22_0 n12ton22_1 :n22_w1_0 :n22_w2_0 :n22_w0_0" intLanes=":n22_6_0 :n22_7_0 :n22_8_0 :n22_3_0 :n22_4_0 :n22_9_0 :n22_c0_0 :n22_c1_0 :n22_c2_0" shape="164.80,201.20 175.20,201.20 175.87,197.87 176.70,196.70 177.87,195.87 179.37,195.37 181.20,195.20 181.20,184.80 158.80,184.80 158.80,195.20 162.13,195.87 163.30,196.70 164.13,197.87 164.63,199.37" radius="6.00">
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
    <junction id="n23" type="traffic_light" x="170.00" y="260.00" incLanes="n24ton23_0 n24ton23_1 n33ton23_0 n33ton23_1 n22ton23_0 n22ton23_1 :n23_w1_0 :n23_w2_0 :n23_w0_0" intLanes=":n23_0_0 :n23_6_0 :n23_7_0 :n23_8_0 :n23_9_0 :n23_5_0 :n23_c0_0 :n23_c1_0 :n23_c2_0" shape="164.80,271.20 175.20,271.20 175.87,267.87 176.70,266.70 177.87,265.87 179.37,265.37 181.20,265.20 181.20,254.80 177.87,254.13 176.70,253.30 175.87,252.13 175.37,250.63 175.20,248.80 164.80,248.80" radius="6.00">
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
    <junction id="n24" type="traffic_light" x="170.00" y="340.00" incLanes="n34ton24_0 n34ton24_1 n23ton24_0 n23ton24_1 n14ton24_0 n14ton24_1 :n24_w1_0 :n24_w2_0 :n24_w0_0" intLanes=":n24_0_0 :n24_6_0 :n24_7_0 :n24_8_0 :n24_9_0 :n24_5_0 :n24_c0_0 :n24_c1_0 :n24_c2_0" shape="181.20,345.20 181.20,334.80 177.87,334.13 176.70,333.30 175.87,332.13 175.37,330.63 175.20,328.80 164.80,328.80 164.13,332.13 163.30,333.30 162.13,334.13 160.63,334.63 158.80,334.80 158.80,345.20" radius="6.00">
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
    <junction id="n30" type="traffic_light" x="280.00" y="0.00" incLanes="n40ton30_0 n40ton30_1 n20ton30_0 n20ton30_1 :n30_w1_0" intLanes=":n30_0_0 :n30_1_0 :n30_c0_0" shape="282.00,5.20 282.00,-5.20 278.00,-5.20 278.00,5.20" radius="1.50">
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
    <junction id="n33" type="traffic_light" x="280.00" y="260.00" incLanes="n34ton33_0 n34ton33_1 n43ton33_0 n43ton33_1 n32ton33_0 n32ton33_1 n23ton33_0 n23ton33_1 :n33_w1_0 :n33_w2_0 :n33_w3_0 :n33_w0_0" intLanes=":n33_12_0 :n33_1_0 :n33_13_0 :n33_14_0 :n33_4_0 :n33_15_0 :n33_16_0 :n33_7_0 :n33_17_0 :n33_18_0 :n33_10_0 :n33_19_0 :n33_c0_0 :n33_c1_0 :n33_c2_0 :n33_c3_0" shape="274.80,271.20 285.20,271.20 285.87,267.87 286.70,266.70 287.87,265.87 289.37,265.37 291.20,265.20 291.20,254.80 287.87,254.13 286.70,253.30 285.87,252.13 285.37,250.63 285.20,248.80 274.80,248.80 274.13,252.13 273.30,253.30 272.13,254.13 270.63,254.63 268.80,254.80 268.80,265.20 272.13,265.87 273.30,266.70 274.13,267.87 274.63,269.37" radius="6.00">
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
    <junction id="n34" type="traffic_light" x="280.00" y="340.00" incLanes="n44ton34_0 n44ton34_1 n33ton34_0 n33ton34_1 n24ton34_0 n24ton34_1 :n34_w1_0 :n34_w2_0 :n34_w0_0" intLanes=":n34_0_0 :n34_6_0 :n34_7_0 :n34_8_0 :n34_9_0 :n34_5_0 :n34_c0_0 :n34_c1_0 :n34_c2_0" shape="291.20,345.20 291.20,334.80 287.87,334.13 286.70,333.30 285.87,332.13 285.37,330.63 285.20,328.80 274.80,328.80 274.13,332.13 273.30,333.30 272.13,334.13 270.63,334.63 268.80,334.80 268.80,345.20" radius="6.00">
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
    <junction id="n40" type="traffic_light" x="350.00" y="0.00" incLanes="n41ton40_0 n41ton40_1 n51ton40_0 n51ton40_1 n30ton40_0 n30ton40_1 :n40_w1_0 :n40_w2_0 :n40_w0_0" intLanes=":n40_6_0 :n40_7_0 :n40_8_0 :n40_3_0 :n40_4_0 :n40_9_0 :n40_c0_0 :n40_c1_0 :n40_c2_0" shape="344.80,11.20 355.20,11.20 355.87,7.87 356.70,6.70 357.87,5.87 359.37,5.37 361.20,5.20 361.20,-5.20 338.80,-5.20 338.80,5.20 342.13,5.87 343.30,6.70 344.13,7.87 344.63,9.37" radius="6.00">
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
    <junction id="n41" type="traffic_light" x="350.00" y="80.00" incLanes="n42ton41_0 n42ton41_1 n51ton41_0 n51ton41_1 n40ton41_0 n40ton41_1 n31ton41_0 n31ton41_1 :n41_w1_0 :n41_w2_0 :n41_w3_0 :n41_w0_0" intLanes=":n41_12_0 :n41_1_0 :n41_13_0 :n41_14_0 :n41_4_0 :n41_15_0 :n41_16_0 :n41_7_0 :n41_17_0 :n41_18_0 :n41_10_0 :n41_19_0 :n41_c0_0 :n41_c1_0 :n41_c2_0 :n41_c3_0" shape="344.80,91.20 355.20,91.20 355.87,87.87 356.70,86.70 357.87,85.87 359.37,85.37 361.20,85.20 361.20,74.80 357.87,74.13 356.70,73.30 355.87,72.13 355.37,70.63 355.20,68.80 344.80,68.80 344.13,72.13 343.30,73.30 342.13,74.13 340.63,74.63 338.80,74.80 338.80,85.20 342.13,85.87 343.30,86.70 344.13,87.87 344.63,89.37" radius="6.00">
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
    <junction id="n42" type="traffic_light" x="350.00" y="190.00" incLanes="n52ton42_0 n52ton42_1 n41ton42_0 n41ton42_1 n32ton42_0 n32ton42_1 :n42_w1_0 :n42_w2_0 :n42_w0_0" intLanes=":n42_0_0 :n42_6_0 :n42_7_0 :n42_8_0 :n42_9_0 :n42_5_0 :n42_c0_0 :n42_c1_0 :n42_c2_0" shape="361.20,195.20 361.20,184.80 357.87,184.13 356.70,183.30 355.87,182.13 355.37,180.63 355.20,178.80 344.80,178.80 344.13,182.13 343.30,183.30 342.13,184.13 340.63,184.63 338.80,184.80 338.80,195.20" radius="6.00">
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
    <junction id="n43" type="traffic_light" x="350.00" y="260.00" incLanes="n44ton43_0 n44ton43_1 n53ton43_0 n53ton43_1 n33ton43_0 n33ton43_1 :n43_w1_0 :n43_w2_0 :n43_w0_0" intLanes=":n43_6_0 :n43_7_0 :n43_8_0 :n43_3_0 :n43_4_0 :n43_9_0 :n43_c0_0 :n43_c1_0 :n43_c2_0" shape="344.80,271.20 355.20,271.20 355.87,267.87 356.70,266.70 357.87,265.87 359.37,265.37 361.20,265.20 361.20,254.80 338.80,254.80 338.80,265.20 342.13,265.87 343.30,266.70 344.13,267.87 344.63,269.37" radius="6.00">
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
    <junction id="n44" type="traffic_light" x="350.00" y="340.00" incLanes="n53ton44_0 n53ton44_1 n43ton44_0 n43ton44_1 n34ton44_0 n34ton44_1 :n44_w1_0 :n44_w2_0 :n44_w0_0" intLanes=":n44_0_0 :n44_6_0 :n44_7_0 :n44_8_0 :n44_9_0 :n44_5_0 :n44_c0_0 :n44_c1_0 :n44_c2_0" shape="361.20,345.20 361.20,334.80 357.87,334.13 356.70,333.30 355.87,332.13 355.37,330.63 355.20,328.80 344.80,328.80 344.13,332.13 343.30,333.30 342.13,334.13 340.63,334.63 338.80,334.80 338.80,345.20" radius="6.00">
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
    <junction id="n51" type="traffic_light" x="440.00" y="80.00" incLanes="n52ton51_0 n52ton51_1 n40ton51_0 n40ton51_1 n41ton51_0 n41ton51_1 :n51_w1_0 :n51_w2_0 :n51_w0_0" intLanes=":n51_6_0 :n51_1_0 :n51_2_0 :n51_7_0 :n51_8_0 :n51_9_0 :n51_c0_0 :n51_c1_0 :n51_c2_0" shape="434.80,91.20 445.20,91.20 445.20,68.80 434.80,68.80 434.13,72.13 433.30,73.30 432.13,74.13 430.63,74.63 428.80,74.80 428.80,85.20 432.13,85.87 433.30,86.70 434.13,87.87 434.63,89.37" radius="6.00">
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
    <junction id="n52" type="traffic_light" x="440.00" y="190.00" incLanes="n53ton52_0 n53ton52_1 n51ton52_0 n51ton52_1 n42ton52_0 n42ton52_1 :n52_w1_0 :n52_w2_0 :n52_w0_0" intLanes=":n52_6_0 :n52_1_0 :n52_2_0 :n52_7_0 :n52_8_0 :n52_9_0 :n52_c0_0 :n52_c1_0 :n52_c2_0" shape="434.80,201.20 445.20,201.20 445.20,178.80 434.80,178.80 434.13,182.13 433.30,183.30 432.13,184.13 430.63,184.63 428.80,184.80 428.80,195.20 432.13,195.87 433.30,196.70 434.13,197.87 434.63,199.37" radius="6.00">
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
    <junction id="n53" type="traffic_light" x="440.00" y="260.00" incLanes="n44ton53_0 n44ton53_1 n52ton53_0 n52ton53_1 n43ton53_0 n43ton53_1 :n53_w1_0 :n53_w2_0 :n53_w0_0" intLanes=":n53_6_0 :n53_1_0 :n53_2_0 :n53_7_0 :n53_8_0 :n53_9_0 :n53_c0_0 :n53_c1_0 :n53_c2_0" shape="434.80,271.20 445.20,271.20 445.20,248.80 434.80,248.80 434.13,252.13 433.30,253.30 432.13,254.13 430.63,254.63 428.80,254.80 428.80,265.20 432.13,265.87 433.30,266.70 434.13,267.87 434.63,269.37" radius="6.00">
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
    <junction id=":n03_6_0" type="internal" x="-0.89" y="266.24" incLanes=":n03_1_0 n02ton03_1" intLanes=":n03_3_0 :n03_4_0 :n03_5_0 :n03_c0_0 :n03_c1_0"/>
    <junction id=":n03_7_0" type="internal" x="2.17" y="267.20" incLanes=":n03_2_0" intLanes=":n03_5_0 :n03_c0_0 :n03_c1_0"/>
    <junction id=":n03_8_0" type="internal" x="-1.03" y="252.80" incLanes=":n03_3_0" intLanes=":n03_0_0 :n03_1_0 :n03_5_0 :n03_c1_0 :n03_c2_0"/>
    <junction id=":n03_9_0" type="internal" x="7.20" y="257.83" incLanes=":n03_4_0" intLanes=":n03_1_0 :n03_c1_0 :n03_c2_0"/>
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
    <junction id=":n12_12_0" type="internal" x="82.80" y="192.17" incLanes=":n12_0_0" intLanes=":n12_4_0 :n12_8_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n12_13_0" type="internal" x="89.11" y="196.24" incLanes=":n12_2_0 n11ton12_1" intLanes=":n12_4_0 :n12_5_0 :n12_6_0 :n12_7_0 :n12_10_0 :n12_11_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_14_0" type="internal" x="92.17" y="197.20" incLanes=":n12_3_0" intLanes=":n12_7_0 :n12_11_0 :n12_c0_0 :n12_c1_0"/>
    <junction id=":n12_15_0" type="internal" x="96.24" y="190.89" incLanes=":n12_5_0 n02ton12_1" intLanes=":n12_1_0 :n12_2_0 :n12_7_0 :n12_8_0 :n12_9_0 :n12_10_0 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_16_0" type="internal" x="97.20" y="187.83" incLanes=":n12_6_0" intLanes=":n12_2_0 :n12_10_0 :n12_c1_0 :n12_c2_0"/>
    <junction id=":n12_17_0" type="internal" x="90.89" y="183.76" incLanes=":n12_8_0 n13ton12_1" intLanes=":n12_0_0 :n12_1_0 :n12_4_0 :n12_5_0 :n12_10_0 :n12_11_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_18_0" type="internal" x="87.83" y="182.80" incLanes=":n12_9_0" intLanes=":n12_1_0 :n12_5_0 :n12_c2_0 :n12_c3_0"/>
    <junction id=":n12_19_0" type="internal" x="83.76" y="189.11" incLanes=":n12_11_0 n22ton12_1" intLanes=":n12_1_0 :n12_2_0 :n12_3_0 :n12_4_0 :n12_7_0 :n12_8_0 :n12_c0_0 :n12_c3_0"/>
    <junction id=":n13_6_0" type="internal" x="82.80" y="262.17" incLanes=":n13_0_0" intLanes=":n13_3_0 :n13_c0_0 :n13_c2_0"/>
    <junction id=":n13_7_0" type="internal" x="90.89" y="253.76" incLanes=":n13_3_0 n14ton13_1" intLanes=":n13_0_0 :n13_1_0 :n13_5_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n13_8_0" type="internal" x="87.83" y="252.80" incLanes=":n13_4_0" intLanes=":n13_1_0 :n13_c1_0 :n13_c2_0"/>
    <junction id=":n13_9_0" type="internal" x="91.03" y="267.20" incLanes=":n13_5_0" intLanes=":n13_1_0 :n13_2_0 :n13_3_0 :n13_c0_0 :n13_c2_0"/>
    <junction id=":n14_6_0" type="internal" x="96.24" y="340.89" incLanes=":n14_1_0 n03ton14_1" intLanes=":n14_3_0 :n14_4_0 :n14_5_0 :n14_c0_0 :n14_c1_0"/>
    <junction id=":n14_7_0" type="internal" x="97.20" y="337.83" incLanes=":n14_2_0" intLanes=":n14_5_0 :n14_c0_0 :n14_c1_0"/>
    <junction id=":n14_8_0" type="internal" x="82.80" y="341.03" incLanes=":n14_3_0" intLanes=":n14_0_0 :n14_1_0 :n14_5_0 :n14_c1_0 :n14_c2_0"/>
    <junction id=":n14_9_0" type="internal" x="87.83" y="332.80" incLanes=":n14_4_0" intLanes=":n14_1_0 :n14_c1_0 :n14_c2_0"/>
    <junction id=":n20_6_0" type="internal" x="162.80" y="2.17" incLanes=":n20_0_0" intLanes=":n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n20_7_0" type="internal" x="177.20" y="-1.03" incLanes=":n20_1_0" intLanes=":n20_3_0 :n20_4_0 :n20_5_0 :n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_8_0" type="internal" x="172.17" y="7.20" incLanes=":n20_2_0" intLanes=":n20_5_0 :n20_c0_0 :n20_c1_0"/>
    <junction id=":n20_9_0" type="internal" x="163.76" y="-0.89" incLanes=":n20_5_0 n30ton20_1" intLanes=":n20_1_0 :n20_2_0 :n20_3_0 :n20_c0_0 :n20_c2_0"/>
    <junction id=":n21_6_0" type="internal" x="176.24" y="80.89" incLanes=":n21_1_0 n11ton21_1" intLanes=":n21_3_0 :n21_4_0 :n21_5_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_7_0" type="internal" x="177.20" y="77.83" incLanes=":n21_2_0" intLanes=":n21_5_0 :n21_c0_0 :n21_c1_0"/>
    <junction id=":n21_8_0" type="internal" x="162.80" y="81.03" incLanes=":n21_3_0" intLanes=":n21_0_0 :n21_1_0 :n21_5_0 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n21_9_0" type="internal" x="167.83" y="72.80" incLanes=":n21_4_0" intLanes=":n21_1_0 :n21_c1_0 :n21_c2_0"/>
    <junction id=":n22_6_0" type="internal" x="162.80" y="192.17" incLanes=":n22_0_0" intLanes=":n22_3_0 :n22_c0_0 :n22_c2_0"/>
    <junction id=":n22_7_0" type="internal" x="177.20" y="188.97" incLanes=":n22_1_0" intLanes=":n22_3_0 :n22_4_0 :n22_5_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_8_0" type="internal" x="172.17" y="197.20" incLanes=":n22_2_0" intLanes=":n22_5_0 :n22_c0_0 :n22_c1_0"/>
    <junction id=":n22_9_0" type="internal" x="163.76" y="189.11" incLanes=":n22_5_0 n32ton22_1" intLanes=":n22_1_0 :n22_2_0 :n22_3_0 :n22_c0_0 :n22_c2_0"/>
    <junction id=":n23_6_0" type="internal" x="169.11" y="266.24" incLanes=":n23_1_0 n22ton23_1" intLanes=":n23_3_0 :n23_4_0 :n23_5_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_7_0" type="internal" x="172.17" y="267.20" incLanes=":n23_2_0" intLanes=":n23_5_0 :n23_c0_0 :n23_c1_0"/>
    <junction id=":n23_8_0" type="internal" x="168.97" y="252.80" incLanes=":n23_3_0" intLanes=":n23_0_0 :n23_1_0 :n23_5_0 :n23_c1_0 :n23_c2_0"/>
    <junction id=":n23_9_0" type="internal" x="177.20" y="257.83" incLanes=":n23_4_0" intLanes=":n23_1_0 :n23_c1_0 :n23_c2_0"/>
    <junction id=":n24_6_0" type="internal" x="176.24" y="340.89" incLanes=":n24_1_0 n14ton24_1" intLanes=":n24_3_0 :n24_4_0 :n24_5_0 :n24_c0_0 :n24_c1_0"/>
    <junction id=":n24_7_0" type="internal" x="177.20" y="337.83" incLanes=":n24_2_0" intLanes=":n24_5_0 :n24_c0_0 :n24_c1_0"/>
    <junction id=":n24_8_0" type="internal" x="162.80" y="341.03" incLanes=":n24_3_0" intLanes=":n24_0_0 :n24_1_0 :n24_5_0 :n24_c1_0 :n24_c2_0"/>
    <junction id=":n24_9_0" type="internal" x="167.83" y="332.80" incLanes=":n24_4_0" intLanes=":n24_1_0 :n24_c1_0 :n24_c2_0"/>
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
    <junction id=":n33_12_0" type="internal" x="272.80" y="262.17" incLanes=":n33_0_0" intLanes=":n33_4_0 :n33_8_0 :n33_c0_0 :n33_c3_0"/>
    <junction id=":n33_13_0" type="internal" x="279.11" y="266.24" incLanes=":n33_2_0 n32ton33_1" intLanes=":n33_4_0 :n33_5_0 :n33_6_0 :n33_7_0 :n33_10_0 :n33_11_0 :n33_c0_0 :n33_c1_0"/>
    <junction id=":n33_14_0" type="internal" x="282.17" y="267.20" incLanes=":n33_3_0" intLanes=":n33_7_0 :n33_11_0 :n33_c0_0 :n33_c1_0"/>
    <junction id=":n33_15_0" type="internal" x="286.24" y="260.89" incLanes=":n33_5_0 n23ton33_1" intLanes=":n33_1_0 :n33_2_0 :n33_7_0 :n33_8_0 :n33_9_0 :n33_10_0 :n33_c1_0 :n33_c2_0"/>
    <junction id=":n33_16_0" type="internal" x="287.20" y="257.83" incLanes=":n33_6_0" intLanes=":n33_2_0 :n33_10_0 :n33_c1_0 :n33_c2_0"/>
    <junction id=":n33_17_0" type="internal" x="280.89" y="253.76" incLanes=":n33_8_0 n34ton33_1" intLanes=":n33_0_0 :n33_1_0 :n33_4_0 :n33_5_0 :n33_10_0 :n33_11_0 :n33_c2_0 :n33_c3_0"/>
    <junction id=":n33_18_0" type="internal" x="277.83" y="252.80" incLanes=":n33_9_0" intLanes=":n33_1_0 :n33_5_0 :n33_c2_0 :n33_c3_0"/>
    <junction id=":n33_19_0" type="internal" x="273.76" y="259.11" incLanes=":n33_11_0 n43ton33_1" intLanes=":n33_1_0 :n33_2_0 :n33_3_0 :n33_4_0 :n33_7_0 :n33_8_0 :n33_c0_0 :n33_c3_0"/>
    <junction id=":n34_6_0" type="internal" x="286.24" y="340.89" incLanes=":n34_1_0 n24ton34_1" intLanes=":n34_3_0 :n34_4_0 :n34_5_0 :n34_c0_0 :n34_c1_0"/>
    <junction id=":n34_7_0" type="internal" x="287.20" y="337.83" incLanes=":n34_2_0" intLanes=":n34_5_0 :n34_c0_0 :n34_c1_0"/>
    <junction id=":n34_8_0" type="internal" x="272.80" y="341.03" incLanes=":n34_3_0" intLanes=":n34_0_0 :n34_1_0 :n34_5_0 :n34_c1_0 :n34_c2_0"/>
    <junction id=":n34_9_0" type="internal" x="277.83" y="332.80" incLanes=":n34_4_0" intLanes=":n34_1_0 :n34_c1_0 :n34_c2_0"/>
    <junction id=":n40_6_0" type="internal" x="342.80" y="2.17" incLanes=":n40_0_0" intLanes=":n40_3_0 :n40_c0_0 :n40_c2_0"/>
    <junction id=":n40_7_0" type="internal" x="357.20" y="-1.03" incLanes=":n40_1_0" intLanes=":n40_3_0 :n40_4_0 :n40_5_0 :n40_c0_0 :n40_c1_0"/>
    <junction id=":n40_8_0" type="internal" x="352.17" y="7.20" incLanes=":n40_2_0" intLanes=":n40_5_0 :n40_c0_0 :n40_c1_0"/>
    <junction id=":n40_9_0" type="internal" x="343.76" y="-0.89" incLanes=":n40_5_0 n51ton40_1" intLanes=":n40_1_0 :n40_2_0 :n40_3_0 :n40_c0_0 :n40_c2_0"/>
    <junction id=":n41_12_0" type="internal" x="342.80" y="82.17" incLanes=":n41_0_0" intLanes=":n41_4_0 :n41_8_0 :n41_c0_0 :n41_c3_0"/>
    <junction id=":n41_13_0" type="internal" x="349.11" y="86.24" incLanes=":n41_2_0 n40ton41_1" intLanes=":n41_4_0 :n41_5_0 :n41_6_0 :n41_7_0 :n41_10_0 :n41_11_0 :n41_c0_0 :n41_c1_0"/>
    <junction id=":n41_14_0" type="internal" x="352.17" y="87.20" incLanes=":n41_3_0" intLanes=":n41_7_0 :n41_11_0 :n41_c0_0 :n41_c1_0"/>
    <junction id=":n41_15_0" type="internal" x="356.24" y="80.89" incLanes=":n41_5_0 n31ton41_1" intLanes=":n41_1_0 :n41_2_0 :n41_7_0 :n41_8_0 :n41_9_0 :n41_10_0 :n41_c1_0 :n41_c2_0"/>
    <junction id=":n41_16_0" type="internal" x="357.20" y="77.83" incLanes=":n41_6_0" intLanes=":n41_2_0 :n41_10_0 :n41_c1_0 :n41_c2_0"/>
    <junction id=":n41_17_0" type="internal" x="350.89" y="73.76" incLanes=":n41_8_0 n42ton41_1" intLanes=":n41_0_0 :n41_1_0 :n41_4_0 :n41_5_0 :n41_10_0 :n41_11_0 :n41_c2_0 :n41_c3_0"/>
    <junction id=":n41_18_0" type="internal" x="347.83" y="72.80" incLanes=":n41_9_0" intLanes=":n41_1_0 :n41_5_0 :n41_c2_0 :n41_c3_0"/>
    <junction id=":n41_19_0" type="internal" x="343.76" y="79.11" incLanes=":n41_11_0 n51ton41_1" intLanes=":n41_1_0 :n41_2_0 :n41_3_0 :n41_4_0 :n41_7_0 :n41_8_0 :n41_c0_0 :n41_c3_0"/>
    <junction id=":n42_6_0" type="internal" x="356.24" y="190.89" incLanes=":n42_1_0 n32ton42_1" intLanes=":n42_3_0 :n42_4_0 :n42_5_0 :n42_c0_0 :n42_c1_0"/>
    <junction id=":n42_7_0" type="internal" x="357.20" y="187.83" incLanes=":n42_2_0" intLanes=":n42_5_0 :n42_c0_0 :n42_c1_0"/>
    <junction id=":n42_8_0" type="internal" x="342.80" y="191.03" incLanes=":n42_3_0" intLanes=":n42_0_0 :n42_1_0 :n42_5_0 :n42_c1_0 :n42_c2_0"/>
    <junction id=":n42_9_0" type="internal" x="347.83" y="182.80" incLanes=":n42_4_0" intLanes=":n42_1_0 :n42_c1_0 :n42_c2_0"/>
    <junction id=":n43_6_0" type="internal" x="342.80" y="262.17" incLanes=":n43_0_0" intLanes=":n43_3_0 :n43_c0_0 :n43_c2_0"/>
    <junction id=":n43_7_0" type="internal" x="357.20" y="258.97" incLanes=":n43_1_0" intLanes=":n43_3_0 :n43_4_0 :n43_5_0 :n43_c0_0 :n43_c1_0"/>
    <junction id=":n43_8_0" type="internal" x="352.17" y="267.20" incLanes=":n43_2_0" intLanes=":n43_5_0 :n43_c0_0 :n43_c1_0"/>
    <junction id=":n43_9_0" type="internal" x="343.76" y="259.11" incLanes=":n43_5_0 n53ton43_1" intLanes=":n43_1_0 :n43_2_0 :n43_3_0 :n43_c0_0 :n43_c2_0"/>
    <junction id=":n44_6_0" type="internal" x="356.24" y="340.89" incLanes=":n44_1_0 n34ton44_1" intLanes=":n44_3_0 :n44_4_0 :n44_5_0 :n44_c0_0 :n44_c1_0"/>
    <junction id=":n44_7_0" type="internal" x="357.20" y="337.83" incLanes=":n44_2_0" intLanes=":n44_5_0 :n44_c0_0 :n44_c1_0"/>
    <junction id=":n44_8_0" type="internal" x="342.80" y="341.03" incLanes=":n44_3_0" intLanes=":n44_0_0 :n44_1_0 :n44_5_0 :n44_c1_0 :n44_c2_0"/>
    <junction id=":n44_9_0" type="internal" x="347.83" y="332.80" incLanes=":n44_4_0" intLanes=":n44_1_0 :n44_c1_0 :n44_c2_0"/>
    <junction id=":n51_6_0" type="internal" x="432.80" y="82.17" incLanes=":n51_0_0" intLanes=":n51_3_0 :n51_c0_0 :n51_c2_0"/>
    <junction id=":n51_7_0" type="internal" x="440.89" y="73.76" incLanes=":n51_3_0 n52ton51_1" intLanes=":n51_0_0 :n51_1_0 :n51_5_0 :n51_c1_0 :n51_c2_0"/>
    <junction id=":n51_8_0" type="internal" x="437.83" y="72.80" incLanes=":n51_4_0" intLanes=":n51_1_0 :n51_c1_0 :n51_c2_0"/>
    <junction id=":n51_9_0" type="internal" x="441.03" y="87.20" incLanes=":n51_5_0" intLanes=":n51_1_0 :n51_2_0 :n51_3_0 :n51_c0_0 :n51_c2_0"/>
    <junction id=":n52_6_0" type="internal" x="432.80" y="192.17" incLanes=":n52_0_0" intLanes=":n52_3_0 :n52_c0_0 :n52_c2_0"/>
    <junction id=":n52_7_0" type="internal" x="440.89" y="183.76" incLanes=":n52_3_0 n53ton52_1" intLanes=":n52_0_0 :n52_1_0 :n52_5_0 :n52_c1_0 :n52_c2_0"/>
    <junction id=":n52_8_0" type="internal" x="437.83" y="182.80" incLanes=":n52_4_0" intLanes=":n52_1_0 :n52_c1_0 :n52_c2_0"/>
    <junction id=":n52_9_0" type="internal" x="441.03" y="197.20" incLanes=":n52_5_0" intLanes=":n52_1_0 :n52_2_0 :n52_3_0 :n52_c0_0 :n52_c2_0"/>
    <junction id=":n53_6_0" type="internal" x="432.80" y="262.17" incLanes=":n53_0_0" intLanes=":n53_3_0 :n53_c0_0 :n53_c2_0"/>
    <junction id=":n53_7_0" type="internal" x="440.89" y="253.76" incLanes=":n53_3_0 n44ton53_1" intLanes=":n53_0_0 :n53_1_0 :n53_5_0 :n53_c1_0 :n53_c2_0"/>
    <junction id=":n53_8_0" type="internal" x="437.83" y="252.80" incLanes=":n53_4_0" intLanes=":n53_1_0 :n53_c1_0 :n53_c2_0"/>
    <junction id=":n53_9_0" type="internal" x="441.03" y="267.20" incLanes=":n53_5_0" intLanes=":n53_1_0 :n53_2_0 :n53_3_0 :n53_c0_0 :n53_c2_0"/>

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
    <connection from="n02ton03" to="n03ton14" fromLane="1" toLane="1" via=":n03_5_0" tl="n03" linkIndex="5" dir="s" state="o"/>
    <connection from="n02ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_9_0" tl="n12" linkIndex="9" dir="r" state="o"/>
    <connection from="n02ton12" to="n12ton22" fromLane="1" toLane="1" via=":n12_10_0" tl="n12" linkIndex="10" dir="s" state="o"/>
    <connection from="n02ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_11_0" tl="n12" linkIndex="11" dir="l" state="o"/>
    <connection from="n03ton02" to="n02ton01" fromLane="1" toLane="1" via=":n02_0_0" tl="n02" linkIndex="0" dir="s" state="o"/>
    <connection from="n03ton02" to="n02ton12" fromLane="1" toLane="1" via=":n02_1_0" tl="n02" linkIndex="1" dir="l" state="o"/>
    <connection from="n03ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_4_0" tl="n13" linkIndex="4" dir="r" state="o"/>
    <connection from="n03ton13" to="n13ton14" fromLane="1" toLane="1" via=":n13_5_0" tl="n13" linkIndex="5" dir="l" state="o"/>
    <connection from="n03ton14" to="n14ton13" fromLane="1" toLane="1" via=":n14_4_0" tl="n14" linkIndex="4" dir="r" state="o"/>
    <connection from="n03ton14" to="n14ton24" fromLane="1" toLane="1" via=":n14_5_0" tl="n14" linkIndex="5" dir="s" state="o"/>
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
    <connection from="n11ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_4_0" tl="n21" linkIndex="4" dir="r" state="o"/>
    <connection from="n11ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_5_0" tl="n21" linkIndex="5" dir="s" state="o"/>
    <connection from="n12ton02" to="n02ton03" fromLane="1" toLane="1" via=":n02_2_0" tl="n02" linkIndex="2" dir="r" state="o"/>
    <connection from="n12ton02" to="n02ton01" fromLane="1" toLane="1" via=":n02_3_0" tl="n02" linkIndex="3" dir="l" state="o"/>
    <connection from="n12ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_0_0" tl="n11" linkIndex="0" dir="r" state="o"/>
    <connection from="n12ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_1_0" tl="n11" linkIndex="1" dir="s" state="o"/>
    <connection from="n12ton11" to="n11ton21" fromLane="1" toLane="1" via=":n11_2_0" tl="n11" linkIndex="2" dir="l" state="o"/>
    <connection from="n12ton13" to="n13ton14" fromLane="1" toLane="1" via=":n13_2_0" tl="n13" linkIndex="2" dir="s" state="o"/>
    <connection from="n12ton13" to="n13ton03" fromLane="1" toLane="1" via=":n13_3_0" tl="n13" linkIndex="3" dir="l" state="o"/>
    <connection from="n12ton22" to="n22ton32" fromLane="1" toLane="1" via=":n22_4_0" tl="n22" linkIndex="4" dir="s" state="o"/>
    <connection from="n12ton22" to="n22ton23" fromLane="1" toLane="1" via=":n22_5_0" tl="n22" linkIndex="5" dir="l" state="o"/>
    <connection from="n13ton03" to="n03ton14" fromLane="1" toLane="1" via=":n03_2_0" tl="n03" linkIndex="2" dir="r" state="o"/>
    <connection from="n13ton03" to="n03ton02" fromLane="1" toLane="1" via=":n03_3_0" tl="n03" linkIndex="3" dir="l" state="o"/>
    <connection from="n13ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_0_0" tl="n12" linkIndex="0" dir="r" state="o"/>
    <connection from="n13ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_1_0" tl="n12" linkIndex="1" dir="s" state="o"/>
    <connection from="n13ton12" to="n12ton22" fromLane="1" toLane="1" via=":n12_2_0" tl="n12" linkIndex="2" dir="l" state="o"/>
    <connection from="n13ton14" to="n14ton24" fromLane="1" toLane="1" via=":n14_2_0" tl="n14" linkIndex="2" dir="r" state="o"/>
    <connection from="n13ton14" to="n14ton03" fromLane="1" toLane="1" via=":n14_3_0" tl="n14" linkIndex="3" dir="l" state="o"/>
    <connection from="n14ton03" to="n03ton02" fromLane="1" toLane="1" via=":n03_0_0" tl="n03" linkIndex="0" dir="s" state="o"/>
    <connection from="n14ton03" to="n03ton13" fromLane="1" toLane="1" via=":n03_1_0" tl="n03" linkIndex="1" dir="l" state="o"/>
    <connection from="n14ton13" to="n13ton03" fromLane="1" toLane="1" via=":n13_0_0" tl="n13" linkIndex="0" dir="r" state="o"/>
    <connection from="n14ton13" to="n13ton12" fromLane="1" toLane="1" via=":n13_1_0" tl="n13" linkIndex="1" dir="s" state="o"/>
    <connection from="n14ton24" to="n24ton23" fromLane="1" toLane="1" via=":n24_4_0" tl="n24" linkIndex="4" dir="r" state="o"/>
    <connection from="n14ton24" to="n24ton34" fromLane="1" toLane="1" via=":n24_5_0" tl="n24" linkIndex="5" dir="s" state="o"/>
    <connection from="n20ton10" to="n10ton11" fromLane="1" toLane="1" via=":n10_2_0" tl="n10" linkIndex="2" dir="r" state="o"/>
    <connection from="n20ton10" to="n10ton01" fromLane="1" toLane="1" via=":n10_3_0" tl="n10" linkIndex="3" dir="s" state="o"/>
    <connection from="n20ton21" to="n21ton31" fromLane="1" toLane="1" via=":n21_2_0" tl="n21" linkIndex="2" dir="r" state="o"/>
    <connection from="n20ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_3_0" tl="n21" linkIndex="3" dir="l" state="o"/>
    <connection from="n20ton30" to="n30ton40" fromLane="1" toLane="1" via=":n30_1_0" tl="n30" linkIndex="1" dir="s" state="o"/>
    <connection from="n21ton11" to="n11ton12" fromLane="1" toLane="1" via=":n11_3_0" tl="n11" linkIndex="3" dir="r" state="o"/>
    <connection from="n21ton11" to="n11ton01" fromLane="1" toLane="1" via=":n11_4_0" tl="n11" linkIndex="4" dir="s" state="o"/>
    <connection from="n21ton11" to="n11ton10" fromLane="1" toLane="1" via=":n11_5_0" tl="n11" linkIndex="5" dir="l" state="o"/>
    <connection from="n21ton20" to="n20ton10" fromLane="1" toLane="1" via=":n20_0_0" tl="n20" linkIndex="0" dir="r" state="o"/>
    <connection from="n21ton20" to="n20ton30" fromLane="1" toLane="1" via=":n20_1_0" tl="n20" linkIndex="1" dir="l" state="o"/>
    <connection from="n21ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_4_0" tl="n31" linkIndex="4" dir="s" state="o"/>
    <connection from="n21ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_5_0" tl="n31" linkIndex="5" dir="l" state="o"/>
    <connection from="n22ton12" to="n12ton13" fromLane="1" toLane="1" via=":n12_3_0" tl="n12" linkIndex="3" dir="r" state="o"/>
    <connection from="n22ton12" to="n12ton02" fromLane="1" toLane="1" via=":n12_4_0" tl="n12" linkIndex="4" dir="s" state="o"/>
    <connection from="n22ton12" to="n12ton11" fromLane="1" toLane="1" via=":n12_5_0" tl="n12" linkIndex="5" dir="l" state="o"/>
    <connection from="n22ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_4_0" tl="n23" linkIndex="4" dir="r" state="o"/>
    <connection from="n22ton23" to="n23ton24" fromLane="1" toLane="1" via=":n23_5_0" tl="n23" linkIndex="5" dir="s" state="o"/>
    <connection from="n22ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_9_0" tl="n32" linkIndex="9" dir="r" state="o"/>
    <connection from="n22ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_10_0" tl="n32" linkIndex="10" dir="s" state="o"/>
    <connection from="n22ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_11_0" tl="n32" linkIndex="11" dir="l" state="o"/>
    <connection from="n23ton22" to="n22ton12" fromLane="1" toLane="1" via=":n22_0_0" tl="n22" linkIndex="0" dir="r" state="o"/>
    <connection from="n23ton22" to="n22ton32" fromLane="1" toLane="1" via=":n22_1_0" tl="n22" linkIndex="1" dir="l" state="o"/>
    <connection from="n23ton24" to="n24ton34" fromLane="1" toLane="1" via=":n24_2_0" tl="n24" linkIndex="2" dir="r" state="o"/>
    <connection from="n23ton24" to="n24ton14" fromLane="1" toLane="1" via=":n24_3_0" tl="n24" linkIndex="3" dir="l" state="o"/>
    <connection from="n23ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_9_0" tl="n33" linkIndex="9" dir="r" state="o"/>
    <connection from="n23ton33" to="n33ton43" fromLane="1" toLane="1" via=":n33_10_0" tl="n33" linkIndex="10" dir="s" state="o"/>
    <connection from="n23ton33" to="n33ton34" fromLane="1" toLane="1" via=":n33_11_0" tl="n33" linkIndex="11" dir="l" state="o"/>
    <connection from="n24ton14" to="n14ton03" fromLane="1" toLane="1" via=":n14_0_0" tl="n14" linkIndex="0" dir="s" state="o"/>
    <connection from="n24ton14" to="n14ton13" fromLane="1" toLane="1" via=":n14_1_0" tl="n14" linkIndex="1" dir="l" state="o"/>
    <connection from="n24ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_0_0" tl="n23" linkIndex="0" dir="s" state="o"/>
    <connection from="n24ton23" to="n23ton33" fromLane="1" toLane="1" via=":n23_1_0" tl="n23" linkIndex="1" dir="l" state="o"/>
    <connection from="n24ton34" to="n34ton33" fromLane="1" toLane="1" via=":n34_4_0" tl="n34" linkIndex="4" dir="r" state="o"/>
    <connection from="n24ton34" to="n34ton44" fromLane="1" toLane="1" via=":n34_5_0" tl="n34" linkIndex="5" dir="s" state="o"/>
    <connection from="n30ton20" to="n20ton21" fromLane="1" toLane="1" via=":n20_2_0" tl="n20" linkIndex="2" dir="r" state="o"/>
    <connection from="n30ton20" to="n20ton10" fromLane="1" toLane="1" via=":n20_3_0" tl="n20" linkIndex="3" dir="s" state="o"/>
    <connection from="n30ton40" to="n40ton51" fromLane="1" toLane="1" via=":n40_4_0" tl="n40" linkIndex="4" dir="s" state="o"/>
    <connection from="n30ton40" to="n40ton41" fromLane="1" toLane="1" via=":n40_5_0" tl="n40" linkIndex="5" dir="l" state="o"/>
    <connection from="n31ton21" to="n21ton11" fromLane="1" toLane="1" via=":n21_0_0" tl="n21" linkIndex="0" dir="s" state="o"/>
    <connection from="n31ton21" to="n21ton20" fromLane="1" toLane="1" via=":n21_1_0" tl="n21" linkIndex="1" dir="l" state="o"/>
    <connection from="n31ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_6_0" tl="n32" linkIndex="6" dir="r" state="o"/>
    <connection from="n31ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_7_0" tl="n32" linkIndex="7" dir="s" state="o"/>
    <connection from="n31ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_8_0" tl="n32" linkIndex="8" dir="l" state="o"/>
    <connection from="n31ton41" to="n41ton40" fromLane="1" toLane="1" via=":n41_9_0" tl="n41" linkIndex="9" dir="r" state="o"/>
    <connection from="n31ton41" to="n41ton51" fromLane="1" toLane="1" via=":n41_10_0" tl="n41" linkIndex="10" dir="s" state="o"/>
    <connection from="n31ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_11_0" tl="n41" linkIndex="11" dir="l" state="o"/>
    <connection from="n32ton22" to="n22ton23" fromLane="1" toLane="1" via=":n22_2_0" tl="n22" linkIndex="2" dir="r" state="o"/>
    <connection from="n32ton22" to="n22ton12" fromLane="1" toLane="1" via=":n22_3_0" tl="n22" linkIndex="3" dir="s" state="o"/>
    <connection from="n32ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_0_0" tl="n31" linkIndex="0" dir="r" state="o"/>
    <connection from="n32ton31" to="n31ton41" fromLane="1" toLane="1" via=":n31_1_0" tl="n31" linkIndex="1" dir="l" state="o"/>
    <connection from="n32ton33" to="n33ton43" fromLane="1" toLane="1" via=":n33_6_0" tl="n33" linkIndex="6" dir="r" state="o"/>
    <connection from="n32ton33" to="n33ton34" fromLane="1" toLane="1" via=":n33_7_0" tl="n33" linkIndex="7" dir="s" state="o"/>
    <connection from="n32ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_8_0" tl="n33" linkIndex="8" dir="l" state="o"/>
    <connection from="n32ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_4_0" tl="n42" linkIndex="4" dir="r" state="o"/>
    <connection from="n32ton42" to="n42ton52" fromLane="1" toLane="1" via=":n42_5_0" tl="n42" linkIndex="5" dir="s" state="o"/>
    <connection from="n33ton23" to="n23ton24" fromLane="1" toLane="1" via=":n23_2_0" tl="n23" linkIndex="2" dir="r" state="o"/>
    <connection from="n33ton23" to="n23ton22" fromLane="1" toLane="1" via=":n23_3_0" tl="n23" linkIndex="3" dir="l" state="o"/>
    <connection from="n33ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_0_0" tl="n32" linkIndex="0" dir="r" state="o"/>
    <connection from="n33ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_1_0" tl="n32" linkIndex="1" dir="s" state="o"/>
    <connection from="n33ton32" to="n32ton42" fromLane="1" toLane="1" via=":n32_2_0" tl="n32" linkIndex="2" dir="l" state="o"/>
    <connection from="n33ton34" to="n34ton44" fromLane="1" toLane="1" via=":n34_2_0" tl="n34" linkIndex="2" dir="r" state="o"/>
    <connection from="n33ton34" to="n34ton24" fromLane="1" toLane="1" via=":n34_3_0" tl="n34" linkIndex="3" dir="l" state="o"/>
    <connection from="n33ton43" to="n43ton53" fromLane="1" toLane="1" via=":n43_4_0" tl="n43" linkIndex="4" dir="s" state="o"/>
    <connection from="n33ton43" to="n43ton44" fromLane="1" toLane="1" via=":n43_5_0" tl="n43" linkIndex="5" dir="l" state="o"/>
    <connection from="n34ton24" to="n24ton14" fromLane="1" toLane="1" via=":n24_0_0" tl="n24" linkIndex="0" dir="s" state="o"/>
    <connection from="n34ton24" to="n24ton23" fromLane="1" toLane="1" via=":n24_1_0" tl="n24" linkIndex="1" dir="l" state="o"/>
    <connection from="n34ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_0_0" tl="n33" linkIndex="0" dir="r" state="o"/>
    <connection from="n34ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_1_0" tl="n33" linkIndex="1" dir="s" state="o"/>
    <connection from="n34ton33" to="n33ton43" fromLane="1" toLane="1" via=":n33_2_0" tl="n33" linkIndex="2" dir="l" state="o"/>
    <connection from="n34ton44" to="n44ton43" fromLane="1" toLane="1" via=":n44_4_0" tl="n44" linkIndex="4" dir="r" state="o"/>
    <connection from="n34ton44" to="n44ton53" fromLane="1" toLane="1" via=":n44_5_0" tl="n44" linkIndex="5" dir="s" state="o"/>
    <connection from="n40ton30" to="n30ton20" fromLane="1" toLane="1" via=":n30_0_0" tl="n30" linkIndex="0" dir="s" state="o"/>
    <connection from="n40ton41" to="n41ton51" fromLane="1" toLane="1" via=":n41_6_0" tl="n41" linkIndex="6" dir="r" state="o"/>
    <connection from="n40ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_7_0" tl="n41" linkIndex="7" dir="s" state="o"/>
    <connection from="n40ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_8_0" tl="n41" linkIndex="8" dir="l" state="o"/>
    <connection from="n40ton51" to="n51ton52" fromLane="1" toLane="1" via=":n51_2_0" tl="n51" linkIndex="2" dir="s" state="o"/>
    <connection from="n40ton51" to="n51ton41" fromLane="1" toLane="1" via=":n51_3_0" tl="n51" linkIndex="3" dir="l" state="o"/>
    <connection from="n41ton31" to="n31ton32" fromLane="1" toLane="1" via=":n31_2_0" tl="n31" linkIndex="2" dir="r" state="o"/>
    <connection from="n41ton31" to="n31ton21" fromLane="1" toLane="1" via=":n31_3_0" tl="n31" linkIndex="3" dir="s" state="o"/>
    <connection from="n41ton40" to="n40ton30" fromLane="1" toLane="1" via=":n40_0_0" tl="n40" linkIndex="0" dir="r" state="o"/>
    <connection from="n41ton40" to="n40ton51" fromLane="1" toLane="1" via=":n40_1_0" tl="n40" linkIndex="1" dir="l" state="o"/>
    <connection from="n41ton42" to="n42ton52" fromLane="1" toLane="1" via=":n42_2_0" tl="n42" linkIndex="2" dir="r" state="o"/>
    <connection from="n41ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_3_0" tl="n42" linkIndex="3" dir="l" state="o"/>
    <connection from="n41ton51" to="n51ton40" fromLane="1" toLane="1" via=":n51_4_0" tl="n51" linkIndex="4" dir="r" state="o"/>
    <connection from="n41ton51" to="n51ton52" fromLane="1" toLane="1" via=":n51_5_0" tl="n51" linkIndex="5" dir="l" state="o"/>
    <connection from="n42ton32" to="n32ton33" fromLane="1" toLane="1" via=":n32_3_0" tl="n32" linkIndex="3" dir="r" state="o"/>
    <connection from="n42ton32" to="n32ton22" fromLane="1" toLane="1" via=":n32_4_0" tl="n32" linkIndex="4" dir="s" state="o"/>
    <connection from="n42ton32" to="n32ton31" fromLane="1" toLane="1" via=":n32_5_0" tl="n32" linkIndex="5" dir="l" state="o"/>
    <connection from="n42ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_0_0" tl="n41" linkIndex="0" dir="r" state="o"/>
    <connection from="n42ton41" to="n41ton40" fromLane="1" toLane="1" via=":n41_1_0" tl="n41" linkIndex="1" dir="s" state="o"/>
    <connection from="n42ton41" to="n41ton51" fromLane="1" toLane="1" via=":n41_2_0" tl="n41" linkIndex="2" dir="l" state="o"/>
    <connection from="n42ton52" to="n52ton51" fromLane="1" toLane="1" via=":n52_4_0" tl="n52" linkIndex="4" dir="r" state="o"/>
    <connection from="n42ton52" to="n52ton53" fromLane="1" toLane="1" via=":n52_5_0" tl="n52" linkIndex="5" dir="l" state="o"/>
    <connection from="n43ton33" to="n33ton34" fromLane="1" toLane="1" via=":n33_3_0" tl="n33" linkIndex="3" dir="r" state="o"/>
    <connection from="n43ton33" to="n33ton23" fromLane="1" toLane="1" via=":n33_4_0" tl="n33" linkIndex="4" dir="s" state="o"/>
    <connection from="n43ton33" to="n33ton32" fromLane="1" toLane="1" via=":n33_5_0" tl="n33" linkIndex="5" dir="l" state="o"/>
    <connection from="n43ton44" to="n44ton53" fromLane="1" toLane="1" via=":n44_2_0" tl="n44" linkIndex="2" dir="r" state="o"/>
    <connection from="n43ton44" to="n44ton34" fromLane="1" toLane="1" via=":n44_3_0" tl="n44" linkIndex="3" dir="l" state="o"/>
    <connection from="n43ton53" to="n53ton52" fromLane="1" toLane="1" via=":n53_4_0" tl="n53" linkIndex="4" dir="r" state="o"/>
    <connection from="n43ton53" to="n53ton44" fromLane="1" toLane="1" via=":n53_5_0" tl="n53" linkIndex="5" dir="l" state="o"/>
    <connection from="n44ton34" to="n34ton24" fromLane="1" toLane="1" via=":n34_0_0" tl="n34" linkIndex="0" dir="s" state="o"/>
    <connection from="n44ton34" to="n34ton33" fromLane="1" toLane="1" via=":n34_1_0" tl="n34" linkIndex="1" dir="l" state="o"/>
    <connection from="n44ton43" to="n43ton33" fromLane="1" toLane="1" via=":n43_0_0" tl="n43" linkIndex="0" dir="r" state="o"/>
    <connection from="n44ton43" to="n43ton53" fromLane="1" toLane="1" via=":n43_1_0" tl="n43" linkIndex="1" dir="l" state="o"/>
    <connection from="n44ton53" to="n53ton43" fromLane="1" toLane="1" via=":n53_0_0" tl="n53" linkIndex="0" dir="r" state="o"/>
    <connection from="n44ton53" to="n53ton52" fromLane="1" toLane="1" via=":n53_1_0" tl="n53" linkIndex="1" dir="s" state="o"/>
    <connection from="n51ton40" to="n40ton41" fromLane="1" toLane="1" via=":n40_2_0" tl="n40" linkIndex="2" dir="r" state="o"/>
    <connection from="n51ton40" to="n40ton30" fromLane="1" toLane="1" via=":n40_3_0" tl="n40" linkIndex="3" dir="s" state="o"/>
    <connection from="n51ton41" to="n41ton42" fromLane="1" toLane="1" via=":n41_3_0" tl="n41" linkIndex="3" dir="r" state="o"/>
    <connection from="n51ton41" to="n41ton31" fromLane="1" toLane="1" via=":n41_4_0" tl="n41" linkIndex="4" dir="s" state="o"/>
    <connection from="n51ton41" to="n41ton40" fromLane="1" toLane="1" via=":n41_5_0" tl="n41" linkIndex="5" dir="l" state="o"/>
    <connection from="n51ton52" to="n52ton53" fromLane="1" toLane="1" via=":n52_2_0" tl="n52" linkIndex="2" dir="s" state="o"/>
    <connection from="n51ton52" to="n52ton42" fromLane="1" toLane="1" via=":n52_3_0" tl="n52" linkIndex="3" dir="l" state="o"/>
    <connection from="n52ton42" to="n42ton32" fromLane="1" toLane="1" via=":n42_0_0" tl="n42" linkIndex="0" dir="s" state="o"/>
    <connection from="n52ton42" to="n42ton41" fromLane="1" toLane="1" via=":n42_1_0" tl="n42" linkIndex="1" dir="l" state="o"/>
    <connection from="n52ton51" to="n51ton41" fromLane="1" toLane="1" via=":n51_0_0" tl="n51" linkIndex="0" dir="r" state="o"/>
    <connection from="n52ton51" to="n51ton40" fromLane="1" toLane="1" via=":n51_1_0" tl="n51" linkIndex="1" dir="s" state="o"/>
    <connection from="n52ton53" to="n53ton44" fromLane="1" toLane="1" via=":n53_2_0" tl="n53" linkIndex="2" dir="s" state="o"/>
    <connection from="n52ton53" to="n53ton43" fromLane="1" toLane="1" via=":n53_3_0" tl="n53" linkIndex="3" dir="l" state="o"/>
    <connection from="n53ton43" to="n43ton44" fromLane="1" toLane="1" via=":n43_2_0" tl="n43" linkIndex="2" dir="r" state="o"/>
    <connection from="n53ton43" to="n43ton33" fromLane="1" toLane="1" via=":n43_3_0" tl="n43" linkIndex="3" dir="s" state="o"/>
    <connection from="n53ton44" to="n44ton34" fromLane="1" toLane="1" via=":n44_0_0" tl="n44" linkIndex="0" dir="s" state="o"/>
    <connection from="n53ton44" to="n44ton43" fromLane="1" toLane="1" via=":n44_1_0" tl="n44" linkIndex="1" dir="l" state="o"/>
    <connection from="n53ton52" to="n52ton42" fromLane="1" toLane="1" via=":n52_0_0" tl="n52" linkIndex="0" dir="r" state="o"/>
    <connection from="n53ton52" to="n52ton51" fromLane="1" toLane="1" via=":n52_1_0" tl="n52" linkIndex="1" dir="s" state="o"/>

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
    <connection from=":n03_2" to="n03ton14" fromLane="0" toLane="1" via=":n03_7_0" dir="r" state="m"/>
    <connection from=":n03_7" to="n03ton14" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n03_3" to="n03ton02" fromLane="0" toLane="1" via=":n03_8_0" dir="l" state="m"/>
    <connection from=":n03_8" to="n03ton02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n03_4" to="n03ton13" fromLane="0" toLane="1" via=":n03_9_0" dir="r" state="m"/>
    <connection from=":n03_9" to="n03ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n03_5" to="n03ton14" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n13_0" to="n13ton03" fromLane="0" toLane="1" via=":n13_6_0" dir="r" state="m"/>
    <connection from=":n13_6" to="n13ton03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_1" to="n13ton12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_2" to="n13ton14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n13_3" to="n13ton03" fromLane="0" toLane="1" via=":n13_7_0" dir="l" state="m"/>
    <connection from=":n13_7" to="n13ton03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n13_4" to="n13ton12" fromLane="0" toLane="1" via=":n13_8_0" dir="r" state="m"/>
    <connection from=":n13_8" to="n13ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n13_5" to="n13ton14" fromLane="0" toLane="1" via=":n13_9_0" dir="l" state="m"/>
    <connection from=":n13_9" to="n13ton14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_0" to="n14ton03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n14_1" to="n14ton13" fromLane="0" toLane="1" via=":n14_6_0" dir="l" state="m"/>
    <connection from=":n14_6" to="n14ton13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_2" to="n14ton24" fromLane="0" toLane="1" via=":n14_7_0" dir="r" state="m"/>
    <connection from=":n14_7" to="n14ton24" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n14_3" to="n14ton03" fromLane="0" toLane="1" via=":n14_8_0" dir="l" state="m"/>
    <connection from=":n14_8" to="n14ton03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n14_4" to="n14ton13" fromLane="0" toLane="1" via=":n14_9_0" dir="r" state="m"/>
    <connection from=":n14_9" to="n14ton13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n14_5" to="n14ton24" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n22_0" to="n22ton12" fromLane="0" toLane="1" via=":n22_6_0" dir="r" state="m"/>
    <connection from=":n22_6" to="n22ton12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_1" to="n22ton32" fromLane="0" toLane="1" via=":n22_7_0" dir="l" state="m"/>
    <connection from=":n22_7" to="n22ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n22_2" to="n22ton23" fromLane="0" toLane="1" via=":n22_8_0" dir="r" state="m"/>
    <connection from=":n22_8" to="n22ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n22_3" to="n22ton12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_4" to="n22ton32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n22_5" to="n22ton23" fromLane="0" toLane="1" via=":n22_9_0" dir="l" state="m"/>
    <connection from=":n22_9" to="n22ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_0" to="n23ton22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n23_1" to="n23ton33" fromLane="0" toLane="1" via=":n23_6_0" dir="l" state="m"/>
    <connection from=":n23_6" to="n23ton33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_2" to="n23ton24" fromLane="0" toLane="1" via=":n23_7_0" dir="r" state="m"/>
    <connection from=":n23_7" to="n23ton24" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_3" to="n23ton22" fromLane="0" toLane="1" via=":n23_8_0" dir="l" state="m"/>
    <connection from=":n23_8" to="n23ton22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n23_4" to="n23ton33" fromLane="0" toLane="1" via=":n23_9_0" dir="r" state="m"/>
    <connection from=":n23_9" to="n23ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n23_5" to="n23ton24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n24_0" to="n24ton14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n24_1" to="n24ton23" fromLane="0" toLane="1" via=":n24_6_0" dir="l" state="m"/>
    <connection from=":n24_6" to="n24ton23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n24_2" to="n24ton34" fromLane="0" toLane="1" via=":n24_7_0" dir="r" state="m"/>
    <connection from=":n24_7" to="n24ton34" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n24_3" to="n24ton14" fromLane="0" toLane="1" via=":n24_8_0" dir="l" state="m"/>
    <connection from=":n24_8" to="n24ton14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n24_4" to="n24ton23" fromLane="0" toLane="1" via=":n24_9_0" dir="r" state="m"/>
    <connection from=":n24_9" to="n24ton23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n24_5" to="n24ton34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_0" to="n30ton20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n30_1" to="n30ton40" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n34_0" to="n34ton24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n34_1" to="n34ton33" fromLane="0" toLane="1" via=":n34_6_0" dir="l" state="m"/>
    <connection from=":n34_6" to="n34ton33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n34_2" to="n34ton44" fromLane="0" toLane="1" via=":n34_7_0" dir="r" state="m"/>
    <connection from=":n34_7" to="n34ton44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n34_3" to="n34ton24" fromLane="0" toLane="1" via=":n34_8_0" dir="l" state="m"/>
    <connection from=":n34_8" to="n34ton24" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n34_4" to="n34ton33" fromLane="0" toLane="1" via=":n34_9_0" dir="r" state="m"/>
    <connection from=":n34_9" to="n34ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n34_5" to="n34ton44" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n42_0" to="n42ton32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n42_1" to="n42ton41" fromLane="0" toLane="1" via=":n42_6_0" dir="l" state="m"/>
    <connection from=":n42_6" to="n42ton41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_2" to="n42ton52" fromLane="0" toLane="1" via=":n42_7_0" dir="r" state="m"/>
    <connection from=":n42_7" to="n42ton52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_3" to="n42ton32" fromLane="0" toLane="1" via=":n42_8_0" dir="l" state="m"/>
    <connection from=":n42_8" to="n42ton32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n42_4" to="n42ton41" fromLane="0" toLane="1" via=":n42_9_0" dir="r" state="m"/>
    <connection from=":n42_9" to="n42ton41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n42_5" to="n42ton52" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_0" to="n43ton33" fromLane="0" toLane="1" via=":n43_6_0" dir="r" state="m"/>
    <connection from=":n43_6" to="n43ton33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n43_1" to="n43ton53" fromLane="0" toLane="1" via=":n43_7_0" dir="l" state="m"/>
    <connection from=":n43_7" to="n43ton53" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n43_2" to="n43ton44" fromLane="0" toLane="1" via=":n43_8_0" dir="r" state="m"/>
    <connection from=":n43_8" to="n43ton44" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n43_3" to="n43ton33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_4" to="n43ton53" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n43_5" to="n43ton44" fromLane="0" toLane="1" via=":n43_9_0" dir="l" state="m"/>
    <connection from=":n43_9" to="n43ton44" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_0" to="n44ton34" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n44_1" to="n44ton43" fromLane="0" toLane="1" via=":n44_6_0" dir="l" state="m"/>
    <connection from=":n44_6" to="n44ton43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_2" to="n44ton53" fromLane="0" toLane="1" via=":n44_7_0" dir="r" state="m"/>
    <connection from=":n44_7" to="n44ton53" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n44_3" to="n44ton34" fromLane="0" toLane="1" via=":n44_8_0" dir="l" state="m"/>
    <connection from=":n44_8" to="n44ton34" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n44_4" to="n44ton43" fromLane="0" toLane="1" via=":n44_9_0" dir="r" state="m"/>
    <connection from=":n44_9" to="n44ton43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n44_5" to="n44ton53" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":n53_2" to="n53ton44" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n53_3" to="n53ton43" fromLane="0" toLane="1" via=":n53_7_0" dir="l" state="m"/>
    <connection from=":n53_7" to="n53ton43" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n53_4" to="n53ton52" fromLane="0" toLane="1" via=":n53_8_0" dir="r" state="m"/>
    <connection from=":n53_8" to="n53ton52" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n53_5" to="n53ton44" fromLane="0" toLane="1" via=":n53_9_0" dir="l" state="m"/>
    <connection from=":n53_9" to="n53ton44" fromLane="0" toLane="1" dir="l" state="m"/>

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
    <connection from="n14ton03" to=":n03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w1" to=":n03_c0" fromLane="0" toLane="0" tl="n03" linkIndex="6" dir="s" state="M"/>
    <connection from=":n03_w1" to="n03ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton03" to=":n03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n03_w2" to=":n03_c1" fromLane="0" toLane="0" tl="n03" linkIndex="7" dir="s" state="M"/>
    <connection from=":n03_w2" to="n03ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n02ton03" to=":n03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n13_w0" to=":n13_c2" fromLane="0" toLane="0" tl="n13" linkIndex="8" dir="s" state="M"/>
    <connection from=":n13_w0" to="n13ton03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n14ton13" to=":n13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w1" to=":n13_c0" fromLane="0" toLane="0" tl="n13" linkIndex="6" dir="s" state="M"/>
    <connection from=":n13_w1" to="n13ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton13" to=":n13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n13_w2" to=":n13_c1" fromLane="0" toLane="0" tl="n13" linkIndex="7" dir="s" state="M"/>
    <connection from=":n13_w2" to="n13ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03ton13" to=":n13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c0" to=":n14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c1" to=":n14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_c2" to=":n14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w0" to=":n14_c2" fromLane="0" toLane="0" tl="n14" linkIndex="8" dir="s" state="M"/>
    <connection from=":n14_w0" to="n14ton03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton14" to=":n14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w1" to=":n14_c0" fromLane="0" toLane="0" tl="n14" linkIndex="6" dir="s" state="M"/>
    <connection from=":n14_w1" to="n14ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n13ton14" to=":n14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n14_w2" to=":n14_c1" fromLane="0" toLane="0" tl="n14" linkIndex="7" dir="s" state="M"/>
    <connection from=":n14_w2" to="n14ton13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n03ton14" to=":n14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n22_c1" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_c2" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w0" to=":n22_c2" fromLane="0" toLane="0" tl="n22" linkIndex="8" dir="s" state="M"/>
    <connection from=":n22_w0" to="n22ton12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton22" to=":n22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w1" to=":n22_c0" fromLane="0" toLane="0" tl="n22" linkIndex="6" dir="s" state="M"/>
    <connection from=":n22_w1" to="n22ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton22" to=":n22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n22_w2" to=":n22_c1" fromLane="0" toLane="0" tl="n22" linkIndex="7" dir="s" state="M"/>
    <connection from=":n22_w2" to="n22ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n12ton22" to=":n22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c0" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c1" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_c2" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w0" to=":n23_c2" fromLane="0" toLane="0" tl="n23" linkIndex="8" dir="s" state="M"/>
    <connection from=":n23_w0" to="n23ton22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton23" to=":n23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w1" to=":n23_c0" fromLane="0" toLane="0" tl="n23" linkIndex="6" dir="s" state="M"/>
    <connection from=":n23_w1" to="n23ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton23" to=":n23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n23_w2" to=":n23_c1" fromLane="0" toLane="0" tl="n23" linkIndex="7" dir="s" state="M"/>
    <connection from=":n23_w2" to="n23ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n22ton23" to=":n23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c0" to=":n24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c1" to=":n24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_c2" to=":n24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w0" to=":n24_c2" fromLane="0" toLane="0" tl="n24" linkIndex="8" dir="s" state="M"/>
    <connection from=":n24_w0" to="n24ton14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n34ton24" to=":n24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w1" to=":n24_c0" fromLane="0" toLane="0" tl="n24" linkIndex="6" dir="s" state="M"/>
    <connection from=":n24_w1" to="n24ton34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n23ton24" to=":n24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n24_w2" to=":n24_c1" fromLane="0" toLane="0" tl="n24" linkIndex="7" dir="s" state="M"/>
    <connection from=":n24_w2" to="n24ton23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n14ton24" to=":n24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_c0" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w0" to="n30ton20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n40ton30" to=":n30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n30_w1" to=":n30_c0" fromLane="0" toLane="0" tl="n30" linkIndex="2" dir="s" state="M"/>
    <connection from=":n30_w1" to="n30ton40" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n34_w0" to=":n34_c2" fromLane="0" toLane="0" tl="n34" linkIndex="8" dir="s" state="M"/>
    <connection from=":n34_w0" to="n34ton24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n44ton34" to=":n34_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_w1" to=":n34_c0" fromLane="0" toLane="0" tl="n34" linkIndex="6" dir="s" state="M"/>
    <connection from=":n34_w1" to="n34ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton34" to=":n34_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n34_w2" to=":n34_c1" fromLane="0" toLane="0" tl="n34" linkIndex="7" dir="s" state="M"/>
    <connection from=":n34_w2" to="n34ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n24ton34" to=":n34_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":n42_w0" to=":n42_c2" fromLane="0" toLane="0" tl="n42" linkIndex="8" dir="s" state="M"/>
    <connection from=":n42_w0" to="n42ton32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n52ton42" to=":n42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w1" to=":n42_c0" fromLane="0" toLane="0" tl="n42" linkIndex="6" dir="s" state="M"/>
    <connection from=":n42_w1" to="n42ton52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n41ton42" to=":n42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n42_w2" to=":n42_c1" fromLane="0" toLane="0" tl="n42" linkIndex="7" dir="s" state="M"/>
    <connection from=":n42_w2" to="n42ton41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n32ton42" to=":n42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c0" to=":n43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c1" to=":n43_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_c2" to=":n43_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w0" to=":n43_c2" fromLane="0" toLane="0" tl="n43" linkIndex="8" dir="s" state="M"/>
    <connection from=":n43_w0" to="n43ton33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n44ton43" to=":n43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w1" to=":n43_c0" fromLane="0" toLane="0" tl="n43" linkIndex="6" dir="s" state="M"/>
    <connection from=":n43_w1" to="n43ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n53ton43" to=":n43_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n43_w2" to=":n43_c1" fromLane="0" toLane="0" tl="n43" linkIndex="7" dir="s" state="M"/>
    <connection from=":n43_w2" to="n43ton53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n33ton43" to=":n43_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c0" to=":n44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c1" to=":n44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_c2" to=":n44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w0" to=":n44_c2" fromLane="0" toLane="0" tl="n44" linkIndex="8" dir="s" state="M"/>
    <connection from=":n44_w0" to="n44ton34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n53ton44" to=":n44_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w1" to=":n44_c0" fromLane="0" toLane="0" tl="n44" linkIndex="6" dir="s" state="M"/>
    <connection from=":n44_w1" to="n44ton53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n43ton44" to=":n44_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n44_w2" to=":n44_c1" fromLane="0" toLane="0" tl="n44" linkIndex="7" dir="s" state="M"/>
    <connection from=":n44_w2" to="n44ton43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n34ton44" to=":n44_w2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="n44ton53" to=":n53_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_w1" to=":n53_c0" fromLane="0" toLane="0" tl="n53" linkIndex="6" dir="s" state="M"/>
    <connection from=":n53_w1" to="n53ton44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n52ton53" to=":n53_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n53_w2" to=":n53_c1" fromLane="0" toLane="0" tl="n53" linkIndex="7" dir="s" state="M"/>
    <connection from=":n53_w2" to="n53ton52" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n43ton53" to=":n53_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
