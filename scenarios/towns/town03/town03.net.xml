<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-17T22:24:29.844069+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town03.nod.xml"/>
        <edge-files value="town03.edg.xml"/>
    </input>

    <output>
        <output-file value="town03.net.tmp.xml"/>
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

    <location netOffset="-20.00,-20.00" convBoundary="0.00,0.00,460.00,460.00" origBoundary="20.00,20.00,480.00,480.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="228.40,241.20 227.80,237.00 226.00,234.00 223.00,232.20 222.80,232.17"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="228.40,241.20 228.40,218.80"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="228.40,241.20 229.11,236.24"/>
    </edge>
    <edge id=":c_12" function="internal">
        <lane id=":c_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="222.80,232.17 218.80,231.60"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="229.11,236.24 229.20,235.60 231.60,231.60 235.60,229.20 241.20,228.40"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="241.20,231.60 237.00,232.20 234.00,234.00 232.20,237.00 232.17,237.20"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="241.20,231.60 218.80,231.60"/>
    </edge>
    <edge id=":c_5" function="internal">
        <lane id=":c_5_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="241.20,231.60 236.24,230.89"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="232.17,237.20 231.60,241.20"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="236.24,230.89 235.60,230.80 231.60,228.40 229.20,224.40 228.40,218.80"/>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="231.60,218.80 232.20,223.00 234.00,226.00 237.00,227.80 237.20,227.83"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="231.60,218.80 231.60,241.20"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="231.60,218.80 230.89,223.76"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="237.20,227.83 241.20,228.40"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="230.89,223.76 230.80,224.40 228.40,228.40 224.40,230.80 218.80,231.60"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.44" shape="218.80,228.40 223.00,227.80 226.00,226.00 227.80,223.00 227.83,222.80"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="218.80,228.40 241.20,228.40"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" disallow="pedestrian" speed="9.55" length="5.01" shape="218.80,228.40 223.76,229.11"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" shape="227.83,222.80 228.40,218.80"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" disallow="pedestrian" speed="9.55" length="15.63" shape="223.76,229.11 224.40,229.20 228.40,231.60 230.80,235.60 231.60,241.20"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="ctoi2 i2toc">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.20,239.20 226.80,239.20" outlineShape="233.30,241.20 226.70,241.20 226.58,238.76 226.06,237.20 233.94,237.20 233.42,238.76"/>
    </edge>
    <edge id=":c_c1" function="crossing" crossingEdges="ctoi0 i0toc">
        <lane id=":c_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="239.20,226.80 239.20,233.20" outlineShape="241.20,226.70 241.20,233.30 238.76,233.42 237.20,233.94 237.20,226.06 238.76,226.58"/>
    </edge>
    <edge id=":c_c2" function="crossing" crossingEdges="ctoi6 i6toc">
        <lane id=":c_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.80,220.80 233.20,220.80" outlineShape="226.70,218.80 233.30,218.80 233.42,221.24 233.94,222.80 226.06,222.80 226.58,221.24"/>
    </edge>
    <edge id=":c_c3" function="crossing" crossingEdges="ctoi4 i4toc">
        <lane id=":c_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="220.80,233.20 220.80,226.80" outlineShape="218.80,233.30 218.80,226.70 221.24,226.58 222.80,226.06 222.80,233.94 221.24,233.42"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="218.80,233.20 218.80,235.20 224.80,241.20 226.80,241.20 226.58,238.76 225.91,236.76 224.80,235.20 223.24,234.09 221.24,233.42"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="233.20,241.20 235.20,241.20 241.20,235.20 241.20,233.20 238.76,233.42 236.76,234.09 235.20,235.20 234.09,236.76 233.42,238.76"/>
    </edge>
    <edge id=":c_w2" function="walkingarea">
        <lane id=":c_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="241.20,226.80 241.20,224.80 235.20,218.80 233.20,218.80 233.42,221.24 234.09,223.24 235.20,224.80 236.76,225.91 238.76,226.58"/>
    </edge>
    <edge id=":c_w3" function="walkingarea">
        <lane id=":c_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.95" width="4.00" shape="226.80,218.80 224.80,218.80 218.80,224.80 218.80,226.80 221.24,226.58 223.24,225.91 224.80,224.80 225.91,223.24 226.58,221.24"/>
    </edge>
    <edge id=":i0_0" function="internal">
        <lane id=":i0_0_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="340.98,231.60 337.04,232.22 334.05,234.07 331.99,237.15 331.87,237.61"/>
    </edge>
    <edge id=":i0_1" function="internal">
        <lane id=":i0_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="340.98,231.60 318.57,231.60"/>
    </edge>
    <edge id=":i0_2" function="internal">
        <lane id=":i0_2_0" index="0" disallow="pedestrian" speed="10.03" length="4.62" shape="340.98,231.60 336.42,230.89"/>
    </edge>
    <edge id=":i0_12" function="internal">
        <lane id=":i0_12_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="331.87,237.61 330.87,241.47"/>
    </edge>
    <edge id=":i0_13" function="internal">
        <lane id=":i0_13_0" index="0" disallow="pedestrian" speed="10.03" length="15.98" shape="336.42,230.89 335.79,230.79 331.84,228.37 329.13,224.33 327.66,218.67"/>
    </edge>
    <edge id=":i0_3" function="internal">
        <lane id=":i0_3_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="330.87,218.53 331.99,222.85 334.05,225.93 337.04,227.78"/>
    </edge>
    <edge id=":i0_4" function="internal">
        <lane id=":i0_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.04" shape="330.87,218.53 331.61,224.90 331.85,230.00 331.61,235.10 330.87,241.47"/>
    </edge>
    <edge id=":i0_5" function="internal">
        <lane id=":i0_5_0" index="0" disallow="pedestrian" speed="9.23" length="5.21" shape="330.87,218.53 330.76,223.74"/>
    </edge>
    <edge id=":i0_14" function="internal">
        <lane id=":i0_14_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="337.04,227.78 340.98,228.40"/>
    </edge>
    <edge id=":i0_15" function="internal">
        <lane id=":i0_15_0" index="0" disallow="pedestrian" speed="9.23" length="15.92" shape="330.76,223.74 330.75,224.25 328.66,228.33 324.60,230.78 318.57,231.60"/>
    </edge>
    <edge id=":i0_6" function="internal">
        <lane id=":i0_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.59" shape="318.57,228.40 323.03,227.79 326.03,225.97 327.57,222.93 327.58,222.76"/>
    </edge>
    <edge id=":i0_7" function="internal">
        <lane id=":i0_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="318.57,228.40 340.98,228.40"/>
    </edge>
    <edge id=":i0_8" function="internal">
        <lane id=":i0_8_0" index="0" disallow="pedestrian" speed="9.23" length="5.27" shape="318.57,228.40 323.79,229.11"/>
    </edge>
    <edge id=":i0_16" function="internal">
        <lane id=":i0_16_0" index="0" disallow="pedestrian" speed="8.02" length="4.09" shape="327.58,222.76 327.66,218.67"/>
    </edge>
    <edge id=":i0_17" function="internal">
        <lane id=":i0_17_0" index="0" disallow="pedestrian" speed="9.23" length="15.86" shape="323.79,229.11 324.60,229.22 328.66,231.67 330.75,235.75 330.87,241.47"/>
    </edge>
    <edge id=":i0_9" function="internal">
        <lane id=":i0_9_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" shape="327.66,241.33 327.57,237.07 326.03,234.03 323.03,232.21 322.57,232.15"/>
    </edge>
    <edge id=":i0_10" function="internal">
        <lane id=":i0_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.76" shape="327.66,241.33 328.40,235.00 328.64,230.00 328.40,225.00 327.66,218.67"/>
    </edge>
    <edge id=":i0_11" function="internal">
        <lane id=":i0_11_0" index="0" disallow="pedestrian" speed="10.03" length="5.12" shape="327.66,241.33 328.95,236.37"/>
    </edge>
    <edge id=":i0_18" function="internal">
        <lane id=":i0_18_0" index="0" disallow="pedestrian" speed="8.02" length="4.04" shape="322.57,232.15 318.57,231.60"/>
    </edge>
    <edge id=":i0_19" function="internal">
        <lane id=":i0_19_0" index="0" disallow="pedestrian" speed="10.03" length="15.47" shape="328.95,236.37 329.13,235.67 331.84,231.63 335.79,229.21 340.98,228.40"/>
    </edge>
    <edge id=":i0_c0" function="crossing" crossingEdges="i0too0 o0toi0">
        <lane id=":i0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="338.98,226.80 338.98,233.20" outlineShape="340.98,226.70 340.98,233.30 338.69,233.44 336.98,234.06 336.98,225.94 338.69,226.56"/>
    </edge>
    <edge id=":i0_c1" function="crossing" crossingEdges="i0toi7 i7toi0">
        <lane id=":i0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="326.34,220.86 332.72,220.30" outlineShape="326.16,218.87 332.54,218.31 333.00,220.91 333.57,222.24 325.79,222.92 326.16,221.30"/>
    </edge>
    <edge id=":i0_c2" function="crossing" crossingEdges="i0toc ctoi0">
        <lane id=":i0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="320.57,233.20 320.57,226.80" outlineShape="318.57,233.30 318.57,226.70 321.15,226.58 322.57,226.12 322.57,233.88 321.15,233.42"/>
    </edge>
    <edge id=":i0_c3" function="crossing" crossingEdges="i0toi2 i2toi0">
        <lane id=":i0_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="332.72,239.70 326.34,239.14" outlineShape="332.54,241.69 326.16,241.13 326.16,238.70 325.79,237.08 333.57,237.76 333.00,239.09"/>
    </edge>
    <edge id=":i0_w0" function="walkingarea">
        <lane id=":i0_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="332.54,241.69 332.49,241.45 334.47,241.72 340.98,235.20 340.98,233.20 338.69,233.44 336.74,234.14 335.15,235.32 333.90,236.97 333.00,239.09"/>
    </edge>
    <edge id=":i0_w1" function="walkingarea">
        <lane id=":i0_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="340.98,226.80 340.98,224.80 334.47,218.28 332.49,218.55 332.54,218.31 333.00,220.91 333.90,223.03 335.15,224.68 336.74,225.86 338.69,226.56"/>
    </edge>
    <edge id=":i0_w2" function="walkingarea">
        <lane id=":i0_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="326.16,218.87 326.05,218.65 324.06,218.92 318.57,224.80 318.57,226.80 321.15,226.58 323.20,225.92 324.72,224.82 325.71,223.28 326.16,221.30"/>
    </edge>
    <edge id=":i0_w3" function="walkingarea">
        <lane id=":i0_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="318.57,233.20 318.57,235.20 324.06,241.08 326.05,241.35 326.16,241.13 326.16,238.70 325.71,236.72 324.72,235.18 323.20,234.08 321.15,233.42"/>
    </edge>
    <edge id=":i2_0" function="internal">
        <lane id=":i2_0_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="228.40,340.98 227.78,337.04 225.93,334.05 222.85,331.99 222.39,331.87"/>
    </edge>
    <edge id=":i2_1" function="internal">
        <lane id=":i2_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="228.40,340.98 228.40,318.57"/>
    </edge>
    <edge id=":i2_2" function="internal">
        <lane id=":i2_2_0" index="0" disallow="pedestrian" speed="10.03" length="4.62" shape="228.40,340.98 229.11,336.42"/>
    </edge>
    <edge id=":i2_12" function="internal">
        <lane id=":i2_12_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="222.39,331.87 218.53,330.87"/>
    </edge>
    <edge id=":i2_13" function="internal">
        <lane id=":i2_13_0" index="0" disallow="pedestrian" speed="10.03" length="15.98" shape="229.11,336.42 229.21,335.79 231.63,331.84 235.67,329.13 241.33,327.66"/>
    </edge>
    <edge id=":i2_3" function="internal">
        <lane id=":i2_3_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="241.47,330.87 237.15,331.99 234.07,334.05 232.22,337.04"/>
    </edge>
    <edge id=":i2_4" function="internal">
        <lane id=":i2_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.04" shape="241.47,330.87 235.10,331.61 230.00,331.85 224.90,331.61 218.53,330.87"/>
    </edge>
    <edge id=":i2_5" function="internal">
        <lane id=":i2_5_0" index="0" disallow="pedestrian" speed="9.23" length="5.21" shape="241.47,330.87 236.26,330.76"/>
    </edge>
    <edge id=":i2_14" function="internal">
        <lane id=":i2_14_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="232.22,337.04 231.60,340.98"/>
    </edge>
    <edge id=":i2_15" function="internal">
        <lane id=":i2_15_0" index="0" disallow="pedestrian" speed="9.23" length="15.92" shape="236.26,330.76 235.75,330.75 231.67,328.66 229.22,324.60 228.40,318.57"/>
    </edge>
    <edge id=":i2_6" function="internal">
        <lane id=":i2_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.59" shape="231.60,318.57 232.21,323.03 234.03,326.03 237.07,327.57 237.24,327.58"/>
    </edge>
    <edge id=":i2_7" function="internal">
        <lane id=":i2_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="231.60,318.57 231.60,340.98"/>
    </edge>
    <edge id=":i2_8" function="internal">
        <lane id=":i2_8_0" index="0" disallow="pedestrian" speed="9.23" length="5.27" shape="231.60,318.57 230.89,323.79"/>
    </edge>
    <edge id=":i2_16" function="internal">
        <lane id=":i2_16_0" index="0" disallow="pedestrian" speed="8.02" length="4.09" shape="237.24,327.58 241.33,327.66"/>
    </edge>
    <edge id=":i2_17" function="internal">
        <lane id=":i2_17_0" index="0" disallow="pedestrian" speed="9.23" length="15.86" shape="230.89,323.79 230.78,324.60 228.33,328.66 224.25,330.75 218.53,330.87"/>
    </edge>
    <edge id=":i2_9" function="internal">
        <lane id=":i2_9_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" shape="218.67,327.66 222.93,327.57 225.97,326.03 227.79,323.03 227.85,322.57"/>
    </edge>
    <edge id=":i2_10" function="internal">
        <lane id=":i2_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.76" shape="218.67,327.66 225.00,328.40 230.00,328.64 235.00,328.40 241.33,327.66"/>
    </edge>
    <edge id=":i2_11" function="internal">
        <lane id=":i2_11_0" index="0" disallow="pedestrian" speed="10.03" length="5.12" shape="218.67,327.66 223.63,328.95"/>
    </edge>
    <edge id=":i2_18" function="internal">
        <lane id=":i2_18_0" index="0" disallow="pedestrian" speed="8.02" length="4.04" shape="227.85,322.57 228.40,318.57"/>
    </edge>
    <edge id=":i2_19" function="internal">
        <lane id=":i2_19_0" index="0" disallow="pedestrian" speed="10.03" length="15.47" shape="223.63,328.95 224.33,329.13 228.37,331.84 230.79,335.79 231.60,340.98"/>
    </edge>
    <edge id=":i2_c0" function="crossing" crossingEdges="i2too2 o2toi2">
        <lane id=":i2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.20,338.98 226.80,338.98" outlineShape="233.30,340.98 226.70,340.98 226.56,338.69 225.94,336.98 234.06,336.98 233.44,338.69"/>
    </edge>
    <edge id=":i2_c1" function="crossing" crossingEdges="i2toi0 i0toi2">
        <lane id=":i2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="239.14,326.34 239.70,332.72" outlineShape="241.13,326.16 241.69,332.54 239.09,333.00 237.76,333.57 237.08,325.79 238.70,326.16"/>
    </edge>
    <edge id=":i2_c2" function="crossing" crossingEdges="i2toc ctoi2">
        <lane id=":i2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.80,320.57 233.20,320.57" outlineShape="226.70,318.57 233.30,318.57 233.42,321.15 233.88,322.57 226.12,322.57 226.58,321.15"/>
    </edge>
    <edge id=":i2_c3" function="crossing" crossingEdges="i2toi3 i3toi2">
        <lane id=":i2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="220.30,332.72 220.86,326.34" outlineShape="218.31,332.54 218.87,326.16 221.30,326.16 222.92,325.79 222.24,333.57 220.91,333.00"/>
    </edge>
    <edge id=":i2_w0" function="walkingarea">
        <lane id=":i2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="218.31,332.54 218.55,332.49 218.28,334.47 224.80,340.98 226.80,340.98 226.56,338.69 225.86,336.74 224.68,335.15 223.03,333.90 220.91,333.00"/>
    </edge>
    <edge id=":i2_w1" function="walkingarea">
        <lane id=":i2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="233.20,340.98 235.20,340.98 241.72,334.47 241.45,332.49 241.69,332.54 239.09,333.00 236.97,333.90 235.32,335.15 234.14,336.74 233.44,338.69"/>
    </edge>
    <edge id=":i2_w2" function="walkingarea">
        <lane id=":i2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="241.13,326.16 241.35,326.05 241.08,324.06 235.20,318.57 233.20,318.57 233.42,321.15 234.08,323.20 235.18,324.72 236.72,325.71 238.70,326.16"/>
    </edge>
    <edge id=":i2_w3" function="walkingarea">
        <lane id=":i2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="226.80,318.57 224.80,318.57 218.92,324.06 218.65,326.05 218.87,326.16 221.30,326.16 223.28,325.71 224.82,324.72 225.92,323.20 226.58,321.15"/>
    </edge>
    <edge id=":i3_0" function="internal">
        <lane id=":i3_0_0" index="0" disallow="pedestrian" speed="8.55" length="10.64" shape="166.15,308.95 162.60,306.88 159.21,306.26 156.22,307.03"/>
    </edge>
    <edge id=":i3_1" function="internal">
        <lane id=":i3_1_0" index="0" disallow="pedestrian" speed="11.11" length="21.46" shape="166.15,308.95 161.31,305.13 157.91,302.09 154.87,298.69 151.05,293.85"/>
    </edge>
    <edge id=":i3_6" function="internal">
        <lane id=":i3_6_0" index="0" disallow="pedestrian" speed="8.55" length="4.08" shape="156.22,307.03 155.98,307.09 152.90,309.36"/>
    </edge>
    <edge id=":i3_2" function="internal">
        <lane id=":i3_2_0" index="0" disallow="pedestrian" speed="11.11" length="21.18" shape="153.42,291.68 157.20,296.49 160.18,299.82 163.51,302.80 168.32,306.58"/>
    </edge>
    <edge id=":i3_3" function="internal">
        <lane id=":i3_3_0" index="0" disallow="pedestrian" speed="9.80" length="5.13" shape="153.42,291.68 156.00,296.11"/>
    </edge>
    <edge id=":i3_7" function="internal">
        <lane id=":i3_7_0" index="0" disallow="pedestrian" speed="9.80" length="14.51" shape="156.00,296.11 156.18,296.42 157.02,300.95 155.93,305.26 152.90,309.36"/>
    </edge>
    <edge id=":i3_4" function="internal">
        <lane id=":i3_4_0" index="0" disallow="pedestrian" speed="8.55" length="10.73" shape="150.64,307.10 152.91,304.02 153.74,300.79 153.12,297.40 153.06,297.29"/>
    </edge>
    <edge id=":i3_5" function="internal">
        <lane id=":i3_5_0" index="0" disallow="pedestrian" speed="9.80" length="15.51" shape="150.64,307.10 154.74,304.07 159.05,302.98 163.58,303.82 164.76,304.50"/>
    </edge>
    <edge id=":i3_8" function="internal">
        <lane id=":i3_8_0" index="0" disallow="pedestrian" speed="8.55" length="3.99" shape="153.06,297.29 151.05,293.85"/>
    </edge>
    <edge id=":i3_9" function="internal">
        <lane id=":i3_9_0" index="0" disallow="pedestrian" speed="9.80" length="4.13" shape="164.76,304.50 168.32,306.58"/>
    </edge>
    <edge id=":i3_c0" function="crossing" crossingEdges="i3toi2 i2toi3">
        <lane id=":i3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="167.71,304.09 163.59,309.00" outlineShape="169.31,305.30 165.06,310.36 163.16,308.91 161.57,308.29 166.13,302.87 169.24,305.38 169.48,305.45 170.69,303.86 156.14,289.31 154.55,290.52 154.62,290.76 157.39,294.19 159.45,296.73 161.28,298.72 163.27,300.55 165.81,302.61 166.13,302.87"/>
    </edge>
    <edge id=":i3_c1" function="crossing" crossingEdges="i3toi4 i4toi3">
        <lane id=":i3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="151.00,296.41 155.91,292.29" outlineShape="149.64,294.94 154.70,290.69 157.13,293.87 151.71,298.43 151.09,296.84"/>
    </edge>
    <edge id=":i3_c2" function="crossing" crossingEdges="i3too3 o3toi3">
        <lane id=":i3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="155.45,309.08 150.92,304.55" outlineShape="154.10,310.56 149.44,305.90 150.90,304.27 151.74,302.54 157.46,308.26 155.73,309.10"/>
    </edge>
    <edge id=":i3_w0" function="walkingarea">
        <lane id=":i3_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.72" width="4.00" shape="154.03,310.49 155.45,311.91 163.78,311.67 165.00,310.08 165.12,310.29 163.16,308.91 161.21,308.15 159.32,307.93 157.49,308.24 155.73,309.10"/>
    </edge>
    <edge id=":i3_w1" function="walkingarea">
        <lane id=":i3_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.34" width="4.00" shape="169.24,305.38 169.48,305.45 170.69,303.86 156.14,289.31 154.55,290.52 154.62,290.76 157.39,294.19 159.45,296.73 161.28,298.72 163.27,300.55 165.81,302.61"/>
    </edge>
    <edge id=":i3_w2" function="walkingarea">
        <lane id=":i3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.72" width="4.00" shape="149.71,294.88 149.92,295.00 148.33,296.22 148.09,304.55 149.51,305.97 150.90,304.27 151.76,302.51 152.07,300.68 151.85,298.79 151.09,296.84"/>
    </edge>
    <edge id=":i4_0" function="internal">
        <lane id=":i4_0_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="129.13,241.47 128.01,237.15 125.95,234.07 122.96,232.22"/>
    </edge>
    <edge id=":i4_1" function="internal">
        <lane id=":i4_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.04" shape="129.13,241.47 128.39,235.10 128.15,230.00 128.39,224.90 129.13,218.53"/>
    </edge>
    <edge id=":i4_2" function="internal">
        <lane id=":i4_2_0" index="0" disallow="pedestrian" speed="9.23" length="5.21" shape="129.13,241.47 129.24,236.26"/>
    </edge>
    <edge id=":i4_12" function="internal">
        <lane id=":i4_12_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="122.96,232.22 119.02,231.60"/>
    </edge>
    <edge id=":i4_13" function="internal">
        <lane id=":i4_13_0" index="0" disallow="pedestrian" speed="9.23" length="15.92" shape="129.24,236.26 129.25,235.75 131.34,231.67 135.40,229.22 141.43,228.40"/>
    </edge>
    <edge id=":i4_3" function="internal">
        <lane id=":i4_3_0" index="0" disallow="pedestrian" speed="8.02" length="11.59" shape="141.43,231.60 136.97,232.21 133.97,234.03 132.43,237.07 132.42,237.24"/>
    </edge>
    <edge id=":i4_4" function="internal">
        <lane id=":i4_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="141.43,231.60 119.02,231.60"/>
    </edge>
    <edge id=":i4_5" function="internal">
        <lane id=":i4_5_0" index="0" disallow="pedestrian" speed="9.23" length="5.27" shape="141.43,231.60 136.21,230.89"/>
    </edge>
    <edge id=":i4_14" function="internal">
        <lane id=":i4_14_0" index="0" disallow="pedestrian" speed="8.02" length="4.09" shape="132.42,237.24 132.34,241.33"/>
    </edge>
    <edge id=":i4_15" function="internal">
        <lane id=":i4_15_0" index="0" disallow="pedestrian" speed="9.23" length="15.86" shape="136.21,230.89 135.40,230.78 131.34,228.33 129.25,224.25 129.13,218.53"/>
    </edge>
    <edge id=":i4_6" function="internal">
        <lane id=":i4_6_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" shape="132.34,218.67 132.43,222.93 133.97,225.97 136.97,227.79 137.43,227.85"/>
    </edge>
    <edge id=":i4_7" function="internal">
        <lane id=":i4_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.76" shape="132.34,218.67 131.60,225.00 131.36,230.00 131.60,235.00 132.34,241.33"/>
    </edge>
    <edge id=":i4_8" function="internal">
        <lane id=":i4_8_0" index="0" disallow="pedestrian" speed="10.03" length="5.12" shape="132.34,218.67 131.05,223.63"/>
    </edge>
    <edge id=":i4_16" function="internal">
        <lane id=":i4_16_0" index="0" disallow="pedestrian" speed="8.02" length="4.04" shape="137.43,227.85 141.43,228.40"/>
    </edge>
    <edge id=":i4_17" function="internal">
        <lane id=":i4_17_0" index="0" disallow="pedestrian" speed="10.03" length="15.47" shape="131.05,223.63 130.87,224.33 128.16,228.37 124.21,230.79 119.02,231.60"/>
    </edge>
    <edge id=":i4_9" function="internal">
        <lane id=":i4_9_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="119.02,228.40 122.96,227.78 125.95,225.93 128.01,222.85 128.13,222.39"/>
    </edge>
    <edge id=":i4_10" function="internal">
        <lane id=":i4_10_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="119.02,228.40 141.43,228.40"/>
    </edge>
    <edge id=":i4_11" function="internal">
        <lane id=":i4_11_0" index="0" disallow="pedestrian" speed="10.03" length="4.62" shape="119.02,228.40 123.58,229.11"/>
    </edge>
    <edge id=":i4_18" function="internal">
        <lane id=":i4_18_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="128.13,222.39 129.13,218.53"/>
    </edge>
    <edge id=":i4_19" function="internal">
        <lane id=":i4_19_0" index="0" disallow="pedestrian" speed="10.03" length="15.98" shape="123.58,229.11 124.21,229.21 128.16,231.63 130.87,235.67 132.34,241.33"/>
    </edge>
    <edge id=":i4_c0" function="crossing" crossingEdges="i4toi3 i3toi4">
        <lane id=":i4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="133.66,239.14 127.28,239.70" outlineShape="133.84,241.13 127.46,241.69 127.00,239.09 126.43,237.76 134.21,237.08 133.84,238.70"/>
    </edge>
    <edge id=":i4_c1" function="crossing" crossingEdges="i4toc ctoi4">
        <lane id=":i4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.43,226.80 139.43,233.20" outlineShape="141.43,226.70 141.43,233.30 138.85,233.42 137.43,233.88 137.43,226.12 138.85,226.58"/>
    </edge>
    <edge id=":i4_c2" function="crossing" crossingEdges="i4toi6 i6toi4">
        <lane id=":i4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="127.28,220.30 133.66,220.86" outlineShape="127.46,218.31 133.84,218.87 133.84,221.30 134.21,222.92 126.43,222.24 127.00,220.91"/>
    </edge>
    <edge id=":i4_c3" function="crossing" crossingEdges="i4too4 o4toi4">
        <lane id=":i4_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="121.02,233.20 121.02,226.80" outlineShape="119.02,233.30 119.02,226.70 121.31,226.56 123.02,225.94 123.02,234.06 121.31,233.44"/>
    </edge>
    <edge id=":i4_w0" function="walkingarea">
        <lane id=":i4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="119.02,233.20 119.02,235.20 125.53,241.72 127.51,241.45 127.46,241.69 127.00,239.09 126.10,236.97 124.85,235.32 123.26,234.14 121.31,233.44"/>
    </edge>
    <edge id=":i4_w1" function="walkingarea">
        <lane id=":i4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="133.84,241.13 133.95,241.35 135.94,241.08 141.43,235.20 141.43,233.20 138.85,233.42 136.80,234.08 135.28,235.18 134.29,236.72 133.84,238.70"/>
    </edge>
    <edge id=":i4_w2" function="walkingarea">
        <lane id=":i4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="141.43,226.80 141.43,224.80 135.94,218.92 133.95,218.65 133.84,218.87 133.84,221.30 134.29,223.28 135.28,224.82 136.80,225.92 138.85,226.58"/>
    </edge>
    <edge id=":i4_w3" function="walkingarea">
        <lane id=":i4_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="127.46,218.31 127.51,218.55 125.53,218.28 119.02,224.80 119.02,226.80 121.31,226.56 123.26,225.86 124.85,224.68 126.10,223.03 127.00,220.91"/>
    </edge>
    <edge id=":i6_0" function="internal">
        <lane id=":i6_0_0" index="0" disallow="pedestrian" speed="8.02" length="11.59" shape="228.40,141.43 227.79,136.97 225.97,133.97 222.93,132.43 222.76,132.42"/>
    </edge>
    <edge id=":i6_1" function="internal">
        <lane id=":i6_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="228.40,141.43 228.40,119.02"/>
    </edge>
    <edge id=":i6_2" function="internal">
        <lane id=":i6_2_0" index="0" disallow="pedestrian" speed="9.23" length="5.27" shape="228.40,141.43 229.11,136.21"/>
    </edge>
    <edge id=":i6_12" function="internal">
        <lane id=":i6_12_0" index="0" disallow="pedestrian" speed="8.02" length="4.09" shape="222.76,132.42 218.67,132.34"/>
    </edge>
    <edge id=":i6_13" function="internal">
        <lane id=":i6_13_0" index="0" disallow="pedestrian" speed="9.23" length="15.86" shape="229.11,136.21 229.22,135.40 231.67,131.34 235.75,129.25 241.47,129.13"/>
    </edge>
    <edge id=":i6_3" function="internal">
        <lane id=":i6_3_0" index="0" disallow="pedestrian" speed="8.02" length="11.65" shape="241.33,132.34 237.07,132.43 234.03,133.97 232.21,136.97 232.15,137.43"/>
    </edge>
    <edge id=":i6_4" function="internal">
        <lane id=":i6_4_0" index="0" disallow="pedestrian" speed="11.11" length="22.76" shape="241.33,132.34 235.00,131.60 230.00,131.36 225.00,131.60 218.67,132.34"/>
    </edge>
    <edge id=":i6_5" function="internal">
        <lane id=":i6_5_0" index="0" disallow="pedestrian" speed="10.03" length="5.12" shape="241.33,132.34 236.37,131.05"/>
    </edge>
    <edge id=":i6_14" function="internal">
        <lane id=":i6_14_0" index="0" disallow="pedestrian" speed="8.02" length="4.04" shape="232.15,137.43 231.60,141.43"/>
    </edge>
    <edge id=":i6_15" function="internal">
        <lane id=":i6_15_0" index="0" disallow="pedestrian" speed="10.03" length="15.47" shape="236.37,131.05 235.67,130.87 231.63,128.16 229.21,124.21 228.40,119.02"/>
    </edge>
    <edge id=":i6_6" function="internal">
        <lane id=":i6_6_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="231.60,119.02 232.22,122.96 234.07,125.95 237.15,128.01 237.61,128.13"/>
    </edge>
    <edge id=":i6_7" function="internal">
        <lane id=":i6_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.41" shape="231.60,119.02 231.60,141.43"/>
    </edge>
    <edge id=":i6_8" function="internal">
        <lane id=":i6_8_0" index="0" disallow="pedestrian" speed="10.03" length="4.62" shape="231.60,119.02 230.89,123.58"/>
    </edge>
    <edge id=":i6_16" function="internal">
        <lane id=":i6_16_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="237.61,128.13 241.47,129.13"/>
    </edge>
    <edge id=":i6_17" function="internal">
        <lane id=":i6_17_0" index="0" disallow="pedestrian" speed="10.03" length="15.98" shape="230.89,123.58 230.79,124.21 228.37,128.16 224.33,130.87 218.67,132.34"/>
    </edge>
    <edge id=":i6_9" function="internal">
        <lane id=":i6_9_0" index="0" disallow="pedestrian" speed="8.81" length="11.69" shape="218.53,129.13 222.85,128.01 225.93,125.95 227.78,122.96"/>
    </edge>
    <edge id=":i6_10" function="internal">
        <lane id=":i6_10_0" index="0" disallow="pedestrian" speed="11.11" length="23.04" shape="218.53,129.13 224.90,128.39 230.00,128.15 235.10,128.39 241.47,129.13"/>
    </edge>
    <edge id=":i6_11" function="internal">
        <lane id=":i6_11_0" index="0" disallow="pedestrian" speed="9.23" length="5.21" shape="218.53,129.13 223.74,129.24"/>
    </edge>
    <edge id=":i6_18" function="internal">
        <lane id=":i6_18_0" index="0" disallow="pedestrian" speed="8.81" length="3.98" shape="227.78,122.96 228.40,119.02"/>
    </edge>
    <edge id=":i6_19" function="internal">
        <lane id=":i6_19_0" index="0" disallow="pedestrian" speed="9.23" length="15.92" shape="223.74,129.24 224.25,129.25 228.33,131.34 230.78,135.40 231.60,141.43"/>
    </edge>
    <edge id=":i6_c0" function="crossing" crossingEdges="i6toc ctoi6">
        <lane id=":i6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.20,139.43 226.80,139.43" outlineShape="233.30,141.43 226.70,141.43 226.58,138.85 226.12,137.43 233.88,137.43 233.42,138.85"/>
    </edge>
    <edge id=":i6_c1" function="crossing" crossingEdges="i6toi7 i7toi6">
        <lane id=":i6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="239.70,127.28 239.14,133.66" outlineShape="241.69,127.46 241.13,133.84 238.70,133.84 237.08,134.21 237.76,126.43 239.09,127.00"/>
    </edge>
    <edge id=":i6_c2" function="crossing" crossingEdges="i6too6 o6toi6">
        <lane id=":i6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.80,121.02 233.20,121.02" outlineShape="226.70,119.02 233.30,119.02 233.44,121.31 234.06,123.02 225.94,123.02 226.56,121.31"/>
    </edge>
    <edge id=":i6_c3" function="crossing" crossingEdges="i6toi4 i4toi6">
        <lane id=":i6_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="220.86,133.66 220.30,127.28" outlineShape="218.87,133.84 218.31,127.46 220.91,127.00 222.24,126.43 222.92,134.21 221.30,133.84"/>
    </edge>
    <edge id=":i6_w0" function="walkingarea">
        <lane id=":i6_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="218.87,133.84 218.65,133.95 218.92,135.94 224.80,141.43 226.80,141.43 226.58,138.85 225.92,136.80 224.82,135.28 223.28,134.29 221.30,133.84"/>
    </edge>
    <edge id=":i6_w1" function="walkingarea">
        <lane id=":i6_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.82" width="4.00" shape="233.20,141.43 235.20,141.43 241.08,135.94 241.35,133.95 241.13,133.84 238.70,133.84 236.72,134.29 235.18,135.28 234.08,136.80 233.42,138.85"/>
    </edge>
    <edge id=":i6_w2" function="walkingarea">
        <lane id=":i6_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="241.69,127.46 241.45,127.51 241.72,125.53 235.20,119.02 233.20,119.02 233.44,121.31 234.14,123.26 235.32,124.85 236.97,126.10 239.09,127.00"/>
    </edge>
    <edge id=":i6_w3" function="walkingarea">
        <lane id=":i6_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.29" width="4.00" shape="226.80,119.02 224.80,119.02 218.28,125.53 218.55,127.51 218.31,127.46 220.91,127.00 223.03,126.10 224.68,124.85 225.86,123.26 226.56,121.31"/>
    </edge>
    <edge id=":i7_0" function="internal">
        <lane id=":i7_0_0" index="0" disallow="pedestrian" speed="11.11" length="21.18" shape="306.58,168.32 302.80,163.51 299.82,160.18 296.49,157.20 291.68,153.42"/>
    </edge>
    <edge id=":i7_1" function="internal">
        <lane id=":i7_1_0" index="0" disallow="pedestrian" speed="9.80" length="5.13" shape="306.58,168.32 304.00,163.89"/>
    </edge>
    <edge id=":i7_6" function="internal">
        <lane id=":i7_6_0" index="0" disallow="pedestrian" speed="9.80" length="14.51" shape="304.00,163.89 303.82,163.58 302.98,159.05 304.07,154.74 307.10,150.64"/>
    </edge>
    <edge id=":i7_2" function="internal">
        <lane id=":i7_2_0" index="0" disallow="pedestrian" speed="8.55" length="10.73" shape="309.36,152.90 307.09,155.98 306.26,159.21 306.88,162.60 306.94,162.71"/>
    </edge>
    <edge id=":i7_3" function="internal">
        <lane id=":i7_3_0" index="0" disallow="pedestrian" speed="9.80" length="15.51" shape="309.36,152.90 305.26,155.93 300.95,157.02 296.42,156.18 295.24,155.50"/>
    </edge>
    <edge id=":i7_7" function="internal">
        <lane id=":i7_7_0" index="0" disallow="pedestrian" speed="8.55" length="3.99" shape="306.94,162.71 308.95,166.15"/>
    </edge>
    <edge id=":i7_8" function="internal">
        <lane id=":i7_8_0" index="0" disallow="pedestrian" speed="9.80" length="4.13" shape="295.24,155.50 291.68,153.42"/>
    </edge>
    <edge id=":i7_4" function="internal">
        <lane id=":i7_4_0" index="0" disallow="pedestrian" speed="8.55" length="10.64" shape="293.85,151.05 297.40,153.12 300.79,153.74 303.78,152.97"/>
    </edge>
    <edge id=":i7_5" function="internal">
        <lane id=":i7_5_0" index="0" disallow="pedestrian" speed="11.11" length="21.46" shape="293.85,151.05 298.69,154.87 302.09,157.91 305.13,161.31 308.95,166.15"/>
    </edge>
    <edge id=":i7_9" function="internal">
        <lane id=":i7_9_0" index="0" disallow="pedestrian" speed="8.55" length="4.08" shape="303.78,152.97 304.02,152.91 307.10,150.64"/>
    </edge>
    <edge id=":i7_c0" function="crossing" crossingEdges="i7toi0 i0toi7">
        <lane id=":i7_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="309.00,163.59 304.09,167.71" outlineShape="310.36,165.06 305.30,169.31 302.87,166.13 308.29,161.57 308.91,163.16"/>
    </edge>
    <edge id=":i7_c1" function="crossing" crossingEdges="i7too7 o7toi7">
        <lane id=":i7_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="304.55,150.92 309.08,155.45" outlineShape="305.90,149.44 310.56,154.10 309.10,155.73 308.26,157.46 302.54,151.74 304.27,150.90"/>
    </edge>
    <edge id=":i7_c2" function="crossing" crossingEdges="i7toi6 i6toi7">
        <lane id=":i7_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.41" width="4.00" shape="292.29,155.91 296.41,151.00" outlineShape="290.69,154.70 294.94,149.64 296.84,151.09 298.43,151.71 293.87,157.13 290.76,154.62 290.52,154.55 289.31,156.14 303.86,170.69 305.45,169.48 305.38,169.24 302.61,165.81 300.55,163.27 298.72,161.28 296.73,159.45 294.19,157.39 293.87,157.13"/>
    </edge>
    <edge id=":i7_w0" function="walkingarea">
        <lane id=":i7_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.34" width="4.00" shape="290.76,154.62 290.52,154.55 289.31,156.14 303.86,170.69 305.45,169.48 305.38,169.24 302.61,165.81 300.55,163.27 298.72,161.28 296.73,159.45 294.19,157.39"/>
    </edge>
    <edge id=":i7_w1" function="walkingarea">
        <lane id=":i7_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.72" width="4.00" shape="310.29,165.12 310.08,165.00 311.67,163.78 311.91,155.45 310.49,154.03 309.10,155.73 308.24,157.49 307.93,159.32 308.15,161.21 308.91,163.16"/>
    </edge>
    <edge id=":i7_w2" function="walkingarea">
        <lane id=":i7_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.72" width="4.00" shape="305.97,149.51 304.55,148.09 296.22,148.33 295.00,149.92 294.88,149.71 296.84,151.09 298.79,151.85 300.68,152.07 302.51,151.76 304.27,150.90"/>
    </edge>
    <edge id=":o0_0" function="internal">
        <lane id=":o0_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.38" shape="456.20,216.65 458.28,223.33 458.97,230.00 458.28,236.67 457.40,239.51"/>
    </edge>
    <edge id=":o0_1" function="internal">
        <lane id=":o0_1_0" index="0" disallow="pedestrian" speed="8.89" length="7.48" shape="456.20,216.65 457.90,223.19 457.74,223.90"/>
    </edge>
    <edge id=":o0_6" function="internal">
        <lane id=":o0_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="457.40,239.51 456.20,243.35"/>
    </edge>
    <edge id=":o0_7" function="internal">
        <lane id=":o0_7_0" index="0" disallow="pedestrian" speed="8.89" length="15.63" shape="457.74,223.90 456.80,227.86 452.91,230.67 446.22,231.60"/>
    </edge>
    <edge id=":o0_2" function="internal">
        <lane id=":o0_2_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="446.22,228.40 450.93,227.74 453.67,225.77 454.44,222.48 454.26,221.79"/>
    </edge>
    <edge id=":o0_3" function="internal">
        <lane id=":o0_3_0" index="0" disallow="pedestrian" speed="8.89" length="19.07" shape="446.22,228.40 452.91,229.33 456.80,232.14 457.90,236.81 457.22,239.44"/>
    </edge>
    <edge id=":o0_8" function="internal">
        <lane id=":o0_8_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="454.26,221.79 453.25,217.88"/>
    </edge>
    <edge id=":o0_9" function="internal">
        <lane id=":o0_9_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="457.22,239.44 456.20,243.35"/>
    </edge>
    <edge id=":o0_4" function="internal">
        <lane id=":o0_4_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="453.25,242.12 454.44,237.52 453.67,234.23 450.93,232.26 450.22,232.16"/>
    </edge>
    <edge id=":o0_5" function="internal">
        <lane id=":o0_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.86" shape="453.25,242.12 455.13,236.06 455.76,230.00 455.13,223.94 454.44,221.71"/>
    </edge>
    <edge id=":o0_10" function="internal">
        <lane id=":o0_10_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="450.22,232.16 446.22,231.60"/>
    </edge>
    <edge id=":o0_11" function="internal">
        <lane id=":o0_11_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="454.44,221.71 453.25,217.88"/>
    </edge>
    <edge id=":o0_c0" function="crossing" crossingEdges="o0too7 o7too0">
        <lane id=":o0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="452.53,220.34 458.45,217.89" outlineShape="451.77,218.49 457.68,216.04 458.99,219.83 452.65,222.46 452.57,221.03"/>
    </edge>
    <edge id=":o0_c1" function="crossing" crossingEdges="o0toi0 i0too0">
        <lane id=":o0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="448.22,233.20 448.22,226.80" outlineShape="446.22,233.30 446.22,226.70 448.87,226.57 450.22,226.09 450.22,233.91 448.87,233.43"/>
    </edge>
    <edge id=":o0_c2" function="crossing" crossingEdges="o0too2 o2too0">
        <lane id=":o0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="458.45,242.11 452.53,239.66" outlineShape="457.68,243.96 451.77,241.51 451.68,241.47 451.77,241.51 452.57,238.97 452.65,237.54 458.99,240.17"/>
    </edge>
    <edge id=":o0_w0" function="walkingarea">
        <lane id=":o0_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="457.68,243.96 459.53,244.72 461.22,239.82 462.24,234.91 462.58,230.00 462.24,225.09 461.22,220.18 459.53,215.28 457.68,216.04 459.29,220.69 460.25,225.35 460.57,230.00 460.25,234.65 459.29,239.31"/>
    </edge>
    <edge id=":o0_w1" function="walkingarea">
        <lane id=":o0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="451.77,218.49 449.92,219.26 446.22,224.80 446.22,226.80 448.87,226.57 450.83,225.88 452.10,224.72 452.68,223.11 452.57,221.03"/>
    </edge>
    <edge id=":o0_w2" function="walkingarea">
        <lane id=":o0_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="446.22,233.20 446.22,235.20 449.92,240.74 451.77,241.51 452.57,238.97 452.68,236.89 452.10,235.28 450.83,234.12 448.87,233.43"/>
    </edge>
    <edge id=":o2_0" function="internal">
        <lane id=":o2_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.38" shape="243.35,456.20 236.67,458.28 230.00,458.97 223.33,458.28 220.49,457.40"/>
    </edge>
    <edge id=":o2_1" function="internal">
        <lane id=":o2_1_0" index="0" disallow="pedestrian" speed="8.89" length="7.48" shape="243.35,456.20 236.81,457.90 236.10,457.74"/>
    </edge>
    <edge id=":o2_6" function="internal">
        <lane id=":o2_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="220.49,457.40 216.65,456.20"/>
    </edge>
    <edge id=":o2_7" function="internal">
        <lane id=":o2_7_0" index="0" disallow="pedestrian" speed="8.89" length="15.63" shape="236.10,457.74 232.14,456.80 229.33,452.91 228.40,446.22"/>
    </edge>
    <edge id=":o2_2" function="internal">
        <lane id=":o2_2_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="231.60,446.22 232.26,450.93 234.23,453.67 237.52,454.44 238.21,454.26"/>
    </edge>
    <edge id=":o2_3" function="internal">
        <lane id=":o2_3_0" index="0" disallow="pedestrian" speed="8.89" length="19.07" shape="231.60,446.22 230.67,452.91 227.86,456.80 223.19,457.90 220.56,457.22"/>
    </edge>
    <edge id=":o2_8" function="internal">
        <lane id=":o2_8_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="238.21,454.26 242.12,453.25"/>
    </edge>
    <edge id=":o2_9" function="internal">
        <lane id=":o2_9_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="220.56,457.22 216.65,456.20"/>
    </edge>
    <edge id=":o2_4" function="internal">
        <lane id=":o2_4_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="217.88,453.25 222.48,454.44 225.77,453.67 227.74,450.93 227.84,450.22"/>
    </edge>
    <edge id=":o2_5" function="internal">
        <lane id=":o2_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.86" shape="217.88,453.25 223.94,455.13 230.00,455.76 236.06,455.13 238.28,454.44"/>
    </edge>
    <edge id=":o2_10" function="internal">
        <lane id=":o2_10_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="227.84,450.22 228.40,446.22"/>
    </edge>
    <edge id=":o2_11" function="internal">
        <lane id=":o2_11_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="238.28,454.44 242.12,453.25"/>
    </edge>
    <edge id=":o2_c0" function="crossing" crossingEdges="o2too0 o0too2">
        <lane id=":o2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="239.66,452.53 242.11,458.45" outlineShape="241.51,451.77 243.96,457.68 240.17,458.99 237.54,452.65 238.97,452.57"/>
    </edge>
    <edge id=":o2_c1" function="crossing" crossingEdges="o2toi2 i2too2">
        <lane id=":o2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.80,448.22 233.20,448.22" outlineShape="226.70,446.22 233.30,446.22 233.43,448.87 233.91,450.22 226.09,450.22 226.57,448.87"/>
    </edge>
    <edge id=":o2_c2" function="crossing" crossingEdges="o2too3 o3too2">
        <lane id=":o2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="217.89,458.45 220.34,452.53" outlineShape="216.04,457.68 218.49,451.77 221.03,452.57 222.46,452.65 219.83,458.99"/>
    </edge>
    <edge id=":o2_w0" function="walkingarea">
        <lane id=":o2_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="216.04,457.68 215.28,459.53 220.18,461.22 225.09,462.24 230.00,462.58 234.91,462.24 239.82,461.22 244.72,459.53 243.96,457.68 239.31,459.29 234.65,460.25 230.00,460.57 225.35,460.25 220.69,459.29"/>
    </edge>
    <edge id=":o2_w1" function="walkingarea">
        <lane id=":o2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="241.51,451.77 240.74,449.92 235.20,446.22 233.20,446.22 233.43,448.87 234.12,450.83 235.28,452.10 236.89,452.68 238.97,452.57"/>
    </edge>
    <edge id=":o2_w2" function="walkingarea">
        <lane id=":o2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="226.80,446.22 224.80,446.22 219.26,449.92 218.49,451.77 221.03,452.57 223.11,452.68 224.72,452.10 225.88,450.83 226.57,448.87"/>
    </edge>
    <edge id=":o3_0" function="internal">
        <lane id=":o3_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.42" shape="79.49,399.38 73.18,396.12 68.02,391.98 63.88,386.82 62.46,384.07"/>
    </edge>
    <edge id=":o3_1" function="internal">
        <lane id=":o3_1_0" index="0" disallow="pedestrian" speed="8.89" length="6.97" shape="79.49,399.38 73.67,395.96 73.55,395.78"/>
    </edge>
    <edge id=":o3_6" function="internal">
        <lane id=":o3_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.01" shape="62.46,384.07 60.62,380.51"/>
    </edge>
    <edge id=":o3_7" function="internal">
        <lane id=":o3_7_0" index="0" disallow="pedestrian" speed="8.89" length="16.14" shape="73.55,395.78 71.14,391.88 71.91,387.14 75.98,381.75"/>
    </edge>
    <edge id=":o3_2" function="internal">
        <lane id=":o3_2_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="78.25,384.02 75.38,387.81 74.84,391.14 76.62,394.02 77.23,394.38"/>
    </edge>
    <edge id=":o3_3" function="internal">
        <lane id=":o3_3_0" index="0" disallow="pedestrian" speed="8.89" length="19.07" shape="78.25,384.02 72.86,388.09 68.12,388.86 64.04,386.33 62.66,383.99"/>
    </edge>
    <edge id=":o3_8" function="internal">
        <lane id=":o3_8_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="77.23,394.38 80.72,396.43"/>
    </edge>
    <edge id=":o3_9" function="internal">
        <lane id=":o3_9_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="62.66,383.99 60.62,380.51"/>
    </edge>
    <edge id=":o3_4" function="internal">
        <lane id=":o3_4_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="63.57,379.28 65.98,383.38 68.86,385.16 72.19,384.62 72.76,384.19"/>
    </edge>
    <edge id=":o3_5" function="internal">
        <lane id=":o3_5_0" index="0" disallow="pedestrian" speed="11.11" length="21.03" shape="63.57,379.28 66.57,385.32 70.12,389.88 74.68,393.43 77.12,394.65"/>
    </edge>
    <edge id=":o3_10" function="internal">
        <lane id=":o3_10_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="72.76,384.19 75.98,381.75"/>
    </edge>
    <edge id=":o3_11" function="internal">
        <lane id=":o3_11_0" index="0" disallow="pedestrian" speed="11.11" length="4.01" shape="77.12,394.65 80.72,396.43"/>
    </edge>
    <edge id=":o3_c0" function="crossing" crossingEdges="o3too2 o2too3">
        <lane id=":o3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="79.48,394.18 77.03,400.10" outlineShape="81.33,394.95 78.88,400.86 75.21,399.27 77.90,392.76 78.97,393.72"/>
    </edge>
    <edge id=":o3_c1" function="crossing" crossingEdges="o3toi3 i3too3">
        <lane id=":o3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="73.44,382.04 77.96,386.56" outlineShape="74.78,380.55 79.37,385.14 77.67,387.19 77.05,388.48 71.52,382.95 72.81,382.33"/>
    </edge>
    <edge id=":o3_c2" function="crossing" crossingEdges="o3too4 o4too3">
        <lane id=":o3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="59.90,382.97 65.82,380.52" outlineShape="59.14,381.12 65.05,378.67 65.14,378.63 66.28,381.03 67.24,382.10 60.73,384.79"/>
    </edge>
    <edge id=":o3_w0" function="walkingarea">
        <lane id=":o3_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="59.14,381.12 57.29,381.89 59.52,386.37 62.34,390.54 65.67,394.33 69.46,397.66 73.63,400.48 78.11,402.71 78.88,400.86 73.31,398.44 69.22,396.23 66.18,393.82 63.77,390.78 61.56,386.69"/>
    </edge>
    <edge id=":o3_w1" function="walkingarea">
        <lane id=":o3_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="81.33,394.95 82.09,393.10 80.79,386.56 79.38,385.15 77.67,387.19 76.77,389.06 76.69,390.78 77.42,392.33 78.97,393.72"/>
    </edge>
    <edge id=":o3_w2" function="walkingarea">
        <lane id=":o3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="74.85,380.62 73.44,379.21 66.90,377.91 65.05,378.67 66.28,381.03 67.67,382.58 69.22,383.31 70.94,383.23 72.81,382.33"/>
    </edge>
    <edge id=":o4_0" function="internal">
        <lane id=":o4_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.38" shape="3.80,243.35 1.72,236.67 1.03,230.00 1.72,223.33 2.60,220.49"/>
    </edge>
    <edge id=":o4_1" function="internal">
        <lane id=":o4_1_0" index="0" disallow="pedestrian" speed="8.89" length="7.48" shape="3.80,243.35 2.10,236.81 2.26,236.10"/>
    </edge>
    <edge id=":o4_6" function="internal">
        <lane id=":o4_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="2.60,220.49 3.80,216.65"/>
    </edge>
    <edge id=":o4_7" function="internal">
        <lane id=":o4_7_0" index="0" disallow="pedestrian" speed="8.89" length="15.63" shape="2.26,236.10 3.20,232.14 7.09,229.33 13.78,228.40"/>
    </edge>
    <edge id=":o4_2" function="internal">
        <lane id=":o4_2_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="13.78,231.60 9.07,232.26 6.33,234.23 5.56,237.52 5.74,238.21"/>
    </edge>
    <edge id=":o4_3" function="internal">
        <lane id=":o4_3_0" index="0" disallow="pedestrian" speed="8.89" length="19.07" shape="13.78,231.60 7.09,230.67 3.20,227.86 2.10,223.19 2.78,220.56"/>
    </edge>
    <edge id=":o4_8" function="internal">
        <lane id=":o4_8_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="5.74,238.21 6.75,242.12"/>
    </edge>
    <edge id=":o4_9" function="internal">
        <lane id=":o4_9_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="2.78,220.56 3.80,216.65"/>
    </edge>
    <edge id=":o4_4" function="internal">
        <lane id=":o4_4_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="6.75,217.88 5.56,222.48 6.33,225.77 9.07,227.74 9.78,227.84"/>
    </edge>
    <edge id=":o4_5" function="internal">
        <lane id=":o4_5_0" index="0" disallow="pedestrian" speed="11.11" length="20.86" shape="6.75,217.88 4.87,223.94 4.24,230.00 4.87,236.06 5.56,238.29"/>
    </edge>
    <edge id=":o4_10" function="internal">
        <lane id=":o4_10_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="9.78,227.84 13.78,228.40"/>
    </edge>
    <edge id=":o4_11" function="internal">
        <lane id=":o4_11_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="5.56,238.29 6.75,242.12"/>
    </edge>
    <edge id=":o4_c0" function="crossing" crossingEdges="o4too3 o3too4">
        <lane id=":o4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="7.47,239.66 1.55,242.11" outlineShape="8.23,241.51 2.32,243.96 2.23,244.00 2.32,243.96 1.01,240.17 7.35,237.54 7.43,238.97"/>
    </edge>
    <edge id=":o4_c1" function="crossing" crossingEdges="o4toi4 i4too4">
        <lane id=":o4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="11.78,226.80 11.78,233.20" outlineShape="13.78,226.70 13.78,233.30 11.13,233.43 9.78,233.91 9.78,226.09 11.13,226.57"/>
    </edge>
    <edge id=":o4_c2" function="crossing" crossingEdges="o4too6 o6too4">
        <lane id=":o4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1.55,217.89 7.47,220.34" outlineShape="2.32,216.04 8.32,218.53 7.43,221.03 7.35,222.46 1.01,219.83"/>
    </edge>
    <edge id=":o4_w0" function="walkingarea">
        <lane id=":o4_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="2.32,216.04 0.47,215.28 -1.22,220.18 -2.24,225.09 -2.58,230.00 -2.24,234.91 -1.22,239.82 0.47,244.72 2.32,243.96 0.71,239.31 -0.25,234.65 -0.57,230.00 -0.25,225.35 0.71,220.69"/>
    </edge>
    <edge id=":o4_w1" function="walkingarea">
        <lane id=":o4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="8.23,241.51 10.08,240.74 13.78,235.20 13.78,233.20 11.13,233.43 9.17,234.12 7.90,235.28 7.32,236.89 7.43,238.97"/>
    </edge>
    <edge id=":o4_w2" function="walkingarea">
        <lane id=":o4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="13.78,226.80 13.78,224.80 10.08,219.26 8.23,218.49 7.43,221.03 7.32,223.11 7.90,224.72 9.17,225.88 11.13,226.57"/>
    </edge>
    <edge id=":o6_0" function="internal">
        <lane id=":o6_0_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="228.40,13.78 227.74,9.07 225.77,6.33 222.48,5.56 221.79,5.74"/>
    </edge>
    <edge id=":o6_1" function="internal">
        <lane id=":o6_1_0" index="0" disallow="pedestrian" speed="8.89" length="19.07" shape="228.40,13.78 229.33,7.09 232.14,3.20 236.81,2.10 239.44,2.78"/>
    </edge>
    <edge id=":o6_6" function="internal">
        <lane id=":o6_6_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="221.79,5.74 217.88,6.75"/>
    </edge>
    <edge id=":o6_7" function="internal">
        <lane id=":o6_7_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="239.44,2.78 243.35,3.80"/>
    </edge>
    <edge id=":o6_2" function="internal">
        <lane id=":o6_2_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="242.12,6.75 237.52,5.56 234.23,6.33 232.26,9.07 232.16,9.78"/>
    </edge>
    <edge id=":o6_3" function="internal">
        <lane id=":o6_3_0" index="0" disallow="pedestrian" speed="11.11" length="20.86" shape="242.12,6.75 236.06,4.87 230.00,4.24 223.94,4.87 221.72,5.56"/>
    </edge>
    <edge id=":o6_8" function="internal">
        <lane id=":o6_8_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="232.16,9.78 231.60,13.78"/>
    </edge>
    <edge id=":o6_9" function="internal">
        <lane id=":o6_9_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="221.72,5.56 217.88,6.75"/>
    </edge>
    <edge id=":o6_4" function="internal">
        <lane id=":o6_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.38" shape="216.65,3.80 223.33,1.72 230.00,1.03 236.67,1.72 239.51,2.60"/>
    </edge>
    <edge id=":o6_5" function="internal">
        <lane id=":o6_5_0" index="0" disallow="pedestrian" speed="8.89" length="7.48" shape="216.65,3.80 223.19,2.10 223.90,2.26"/>
    </edge>
    <edge id=":o6_10" function="internal">
        <lane id=":o6_10_0" index="0" disallow="pedestrian" speed="11.11" length="4.02" shape="239.51,2.60 243.35,3.80"/>
    </edge>
    <edge id=":o6_11" function="internal">
        <lane id=":o6_11_0" index="0" disallow="pedestrian" speed="8.89" length="15.63" shape="223.90,2.26 227.86,3.20 230.67,7.09 231.60,13.78"/>
    </edge>
    <edge id=":o6_c0" function="crossing" crossingEdges="o6toi6 i6too6">
        <lane id=":o6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.20,11.78 226.80,11.78" outlineShape="233.30,13.78 226.70,13.78 226.57,11.13 226.09,9.78 233.91,9.78 233.43,11.13"/>
    </edge>
    <edge id=":o6_c1" function="crossing" crossingEdges="o6too7 o7too6">
        <lane id=":o6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="242.11,1.55 239.66,7.47" outlineShape="243.96,2.32 241.51,8.23 238.97,7.43 237.54,7.35 240.17,1.01"/>
    </edge>
    <edge id=":o6_c2" function="crossing" crossingEdges="o6too4 o4too6">
        <lane id=":o6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="220.34,7.47 217.89,1.55" outlineShape="218.49,8.23 216.04,2.32 219.83,1.01 222.46,7.35 221.03,7.43"/>
    </edge>
    <edge id=":o6_w0" function="walkingarea">
        <lane id=":o6_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="218.49,8.23 219.26,10.08 224.80,13.78 226.80,13.78 226.57,11.13 225.88,9.17 224.72,7.90 223.11,7.32 221.03,7.43"/>
    </edge>
    <edge id=":o6_w1" function="walkingarea">
        <lane id=":o6_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="233.20,13.78 235.20,13.78 240.74,10.08 241.51,8.23 238.97,7.43 236.89,7.32 235.28,7.90 234.12,9.17 233.43,11.13"/>
    </edge>
    <edge id=":o6_w2" function="walkingarea">
        <lane id=":o6_w2_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="243.96,2.32 244.72,0.47 239.82,-1.22 234.91,-2.24 230.00,-2.58 225.09,-2.24 220.18,-1.22 215.28,0.47 216.04,2.32 220.69,0.71 225.35,-0.25 230.00,-0.57 234.65,-0.25 239.31,0.71"/>
    </edge>
    <edge id=":o7_0" function="internal">
        <lane id=":o7_0_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="396.43,80.72 394.02,76.62 391.14,74.84 387.81,75.38 387.24,75.81"/>
    </edge>
    <edge id=":o7_1" function="internal">
        <lane id=":o7_1_0" index="0" disallow="pedestrian" speed="11.11" length="21.03" shape="396.43,80.72 393.43,74.68 389.88,70.12 385.32,66.57 382.88,65.35"/>
    </edge>
    <edge id=":o7_6" function="internal">
        <lane id=":o7_6_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="387.24,75.81 384.02,78.25"/>
    </edge>
    <edge id=":o7_7" function="internal">
        <lane id=":o7_7_0" index="0" disallow="pedestrian" speed="11.11" length="4.01" shape="382.88,65.35 379.28,63.57"/>
    </edge>
    <edge id=":o7_2" function="internal">
        <lane id=":o7_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.42" shape="380.51,60.62 386.82,63.88 391.98,68.02 396.12,73.18 397.54,75.93"/>
    </edge>
    <edge id=":o7_3" function="internal">
        <lane id=":o7_3_0" index="0" disallow="pedestrian" speed="8.89" length="6.97" shape="380.51,60.62 386.33,64.04 386.45,64.22"/>
    </edge>
    <edge id=":o7_8" function="internal">
        <lane id=":o7_8_0" index="0" disallow="pedestrian" speed="11.11" length="4.01" shape="397.54,75.93 399.38,79.49"/>
    </edge>
    <edge id=":o7_9" function="internal">
        <lane id=":o7_9_0" index="0" disallow="pedestrian" speed="8.89" length="16.14" shape="386.45,64.22 388.86,68.12 388.09,72.86 384.02,78.25"/>
    </edge>
    <edge id=":o7_4" function="internal">
        <lane id=":o7_4_0" index="0" disallow="pedestrian" speed="7.55" length="12.23" shape="381.75,75.98 384.62,72.19 385.16,68.86 383.38,65.98 382.77,65.62"/>
    </edge>
    <edge id=":o7_5" function="internal">
        <lane id=":o7_5_0" index="0" disallow="pedestrian" speed="8.89" length="19.07" shape="381.75,75.98 387.14,71.91 391.88,71.14 395.96,73.67 397.34,76.01"/>
    </edge>
    <edge id=":o7_10" function="internal">
        <lane id=":o7_10_0" index="0" disallow="pedestrian" speed="7.55" length="4.04" shape="382.77,65.62 379.28,63.57"/>
    </edge>
    <edge id=":o7_11" function="internal">
        <lane id=":o7_11_0" index="0" disallow="pedestrian" speed="8.89" length="4.04" shape="397.34,76.01 399.38,79.49"/>
    </edge>
    <edge id=":o7_c0" function="crossing" crossingEdges="o7too0 o0too7">
        <lane id=":o7_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="400.10,77.03 394.18,79.48" outlineShape="400.95,78.84 394.86,81.37 393.72,78.97 392.76,77.90 399.27,75.21"/>
    </edge>
    <edge id=":o7_c1" function="crossing" crossingEdges="o7too6 o6too7">
        <lane id=":o7_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="380.52,65.82 382.97,59.90" outlineShape="378.67,65.05 381.12,59.14 384.79,60.73 382.10,67.24 381.03,66.28"/>
    </edge>
    <edge id=":o7_c2" function="crossing" crossingEdges="o7toi7 i7too7">
        <lane id=":o7_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="386.56,77.96 382.04,73.44" outlineShape="385.15,79.38 380.62,74.85 382.33,72.81 382.95,71.52 388.48,77.05 387.19,77.67"/>
    </edge>
    <edge id=":o7_w0" function="walkingarea">
        <lane id=":o7_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="385.15,79.38 386.56,80.79 393.10,82.09 394.95,81.33 393.72,78.97 392.33,77.42 390.78,76.69 389.06,76.77 387.19,77.67"/>
    </edge>
    <edge id=":o7_w1" function="walkingarea">
        <lane id=":o7_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.38" width="4.00" shape="400.86,78.88 402.71,78.11 400.48,73.63 397.66,69.46 394.33,65.67 390.54,62.34 386.37,59.52 381.89,57.29 381.12,59.14 386.69,61.56 390.78,63.77 393.82,66.18 396.23,69.22 398.44,73.31"/>
    </edge>
    <edge id=":o7_w2" function="walkingarea">
        <lane id=":o7_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="378.67,65.05 377.91,66.90 379.21,73.44 380.62,74.85 382.33,72.81 383.23,70.94 383.31,69.22 382.58,67.67 381.03,66.28"/>
    </edge>

    <edge id="ctoi0" from="c" to="i0" priority="-1">
        <lane id="ctoi0_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="241.20,225.80 318.57,225.80"/>
        <lane id="ctoi0_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="241.20,228.40 318.57,228.40"/>
    </edge>
    <edge id="ctoi2" from="c" to="i2" priority="-1">
        <lane id="ctoi2_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="234.20,241.20 234.20,318.57"/>
        <lane id="ctoi2_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="231.60,241.20 231.60,318.57"/>
    </edge>
    <edge id="ctoi4" from="c" to="i4" priority="-1">
        <lane id="ctoi4_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="218.80,234.20 141.43,234.20"/>
        <lane id="ctoi4_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="218.80,231.60 141.43,231.60"/>
    </edge>
    <edge id="ctoi6" from="c" to="i6" priority="-1">
        <lane id="ctoi6_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="225.80,218.80 225.80,141.43"/>
        <lane id="ctoi6_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="228.40,218.80 228.40,141.43"/>
    </edge>
    <edge id="i0toc" from="i0" to="c" priority="-1">
        <lane id="i0toc_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="318.57,234.20 241.20,234.20"/>
        <lane id="i0toc_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="318.57,231.60 241.20,231.60"/>
    </edge>
    <edge id="i0toi2" from="i0" to="i2" priority="-1" shape="330.00,230.00 329.62,238.72 328.48,247.36 326.59,255.88 323.97,264.20 320.63,272.26 316.60,280.00 311.92,287.36 306.60,294.28 300.71,300.71 294.28,306.60 287.36,311.92 280.00,316.60 272.26,320.63 264.20,323.97 255.88,326.59 247.36,328.48 238.72,329.62 230.00,330.00">
        <lane id="i0toi2_0" index="0" allow="pedestrian" speed="11.11" length="138.47" width="2.00" shape="333.48,241.58 332.62,248.09 330.65,256.97 327.92,265.64 324.44,274.04 320.24,282.10 315.36,289.77 309.82,296.98 303.68,303.68 296.98,309.82 289.77,315.36 282.10,320.24 274.04,324.44 265.64,327.92 256.97,330.65 248.09,332.62 241.58,333.48"/>
        <lane id="i0toi2_1" index="1" disallow="pedestrian" speed="11.11" length="138.47" shape="330.87,241.47 330.06,247.64 328.14,256.29 325.48,264.75 322.08,272.94 317.99,280.80 313.23,288.28 307.83,295.31 301.84,301.84 295.31,307.83 288.28,313.23 280.80,317.99 272.94,322.08 264.75,325.48 256.29,328.14 247.64,330.06 241.47,330.87"/>
    </edge>
    <edge id="i0toi7" from="i0" to="i7" priority="-1" shape="330.00,230.00 329.62,221.28 328.48,212.64 326.59,204.12 323.97,195.80 320.63,187.74 316.60,180.00 311.92,172.64 306.60,165.72 300.71,159.29">
        <lane id="i0toi7_0" index="0" allow="pedestrian" speed="11.11" length="54.42" width="2.00" shape="325.05,218.78 324.34,213.37 322.53,205.21 320.02,197.24 316.82,189.52 312.96,182.10 308.48,175.05 304.66,170.08"/>
        <lane id="i0toi7_1" index="1" disallow="pedestrian" speed="11.11" length="54.42" shape="327.66,218.67 326.90,212.92 325.04,204.53 322.46,196.35 319.18,188.42 315.21,180.80 310.61,173.56 306.58,168.32"/>
    </edge>
    <edge id="i0too0" from="i0" to="o0" priority="-1">
        <lane id="i0too0_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="340.98,225.80 446.22,225.80"/>
        <lane id="i0too0_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="340.98,228.40 446.22,228.40"/>
    </edge>
    <edge id="i2toc" from="i2" to="c" priority="-1">
        <lane id="i2toc_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="225.80,318.57 225.80,241.20"/>
        <lane id="i2toc_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="228.40,318.57 228.40,241.20"/>
    </edge>
    <edge id="i2toi0" from="i2" to="i0" priority="-1" shape="230.00,330.00 238.72,329.62 247.36,328.48 255.88,326.59 264.20,323.97 272.26,320.63 280.00,316.60 287.36,311.92 294.28,306.60 300.71,300.71 306.60,294.28 311.92,287.36 316.60,280.00 320.63,272.26 323.97,264.20 326.59,255.88 328.48,247.36 329.62,238.72 330.00,230.00">
        <lane id="i2toi0_0" index="0" allow="pedestrian" speed="11.11" length="129.86" width="2.00" shape="241.22,325.05 246.63,324.34 254.79,322.53 262.76,320.02 270.48,316.82 277.90,312.96 284.95,308.48 291.58,303.38 297.74,297.74 303.38,291.58 308.48,284.95 312.96,277.90 316.82,270.48 320.02,262.76 322.53,254.79 324.34,246.63 325.05,241.22"/>
        <lane id="i2toi0_1" index="1" disallow="pedestrian" speed="11.11" length="129.86" shape="241.33,327.66 247.08,326.90 255.47,325.04 263.65,322.46 271.58,319.18 279.20,315.21 286.44,310.61 293.25,305.37 299.58,299.58 305.37,293.25 310.61,286.44 315.21,279.20 319.18,271.58 322.46,263.65 325.04,255.47 326.90,247.08 327.66,241.33"/>
    </edge>
    <edge id="i2toi3" from="i2" to="i3" priority="-1" shape="230.00,330.00 221.28,329.62 212.64,328.48 204.12,326.59 195.80,323.97 187.74,320.63 180.00,316.60 172.64,311.92 165.72,306.60 159.29,300.71">
        <lane id="i2toi3_0" index="0" allow="pedestrian" speed="11.11" length="58.47" width="2.00" shape="218.42,333.48 211.91,332.62 203.03,330.65 194.36,327.92 185.96,324.44 177.90,320.24 170.23,315.36 164.39,310.88"/>
        <lane id="i2toi3_1" index="1" disallow="pedestrian" speed="11.11" length="58.47" shape="218.53,330.87 212.36,330.06 203.71,328.14 195.25,325.48 187.06,322.08 179.20,317.99 171.72,313.23 166.15,308.95"/>
    </edge>
    <edge id="i2too2" from="i2" to="o2" priority="-1">
        <lane id="i2too2_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="234.20,340.98 234.20,446.22"/>
        <lane id="i2too2_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="231.60,340.98 231.60,446.22"/>
    </edge>
    <edge id="i3toi2" from="i3" to="i2" priority="-1" shape="159.29,300.71 165.72,306.60 172.64,311.92 180.00,316.60 187.74,320.63 195.80,323.97 204.12,326.59 212.64,328.48 221.28,329.62 230.00,330.00">
        <lane id="i3toi2_0" index="0" allow="pedestrian" speed="11.11" length="54.42" width="2.00" shape="170.08,304.66 175.05,308.48 182.10,312.96 189.52,316.82 197.24,320.02 205.21,322.53 213.37,324.34 218.78,325.05"/>
        <lane id="i3toi2_1" index="1" disallow="pedestrian" speed="11.11" length="54.42" shape="168.32,306.58 173.56,310.61 180.80,315.21 188.42,319.18 196.35,322.46 204.53,325.04 212.92,326.90 218.67,327.66"/>
    </edge>
    <edge id="i3toi4" from="i3" to="i4" priority="-1" shape="159.29,300.71 153.40,294.28 148.08,287.36 143.40,280.00 139.37,272.26 136.03,264.20 133.41,255.88 131.52,247.36 130.38,238.72 130.00,230.00">
        <lane id="i3toi4_0" index="0" allow="pedestrian" speed="11.11" length="58.47" width="2.00" shape="149.12,295.61 144.64,289.77 139.76,282.10 135.56,274.04 132.08,265.64 129.35,256.97 127.38,248.09 126.52,241.58"/>
        <lane id="i3toi4_1" index="1" disallow="pedestrian" speed="11.11" length="58.47" shape="151.05,293.85 146.77,288.28 142.01,280.80 137.92,272.94 134.52,264.75 131.86,256.29 129.94,247.64 129.13,241.47"/>
    </edge>
    <edge id="i3too3" from="i3" to="o3" priority="-1">
        <lane id="i3too3_0" index="0" allow="pedestrian" speed="11.11" length="105.58" width="2.00" shape="154.74,311.20 80.09,385.85"/>
        <lane id="i3too3_1" index="1" disallow="pedestrian" speed="11.11" length="105.58" shape="152.90,309.36 78.25,384.02"/>
    </edge>
    <edge id="i4toc" from="i4" to="c" priority="-1">
        <lane id="i4toc_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="141.43,225.80 218.80,225.80"/>
        <lane id="i4toc_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="141.43,228.40 218.80,228.40"/>
    </edge>
    <edge id="i4toi3" from="i4" to="i3" priority="-1" shape="130.00,230.00 130.38,238.72 131.52,247.36 133.41,255.88 136.03,264.20 139.37,272.26 143.40,280.00 148.08,287.36 153.40,294.28 159.29,300.71">
        <lane id="i4toi3_0" index="0" allow="pedestrian" speed="11.11" length="54.42" width="2.00" shape="134.95,241.22 135.66,246.63 137.47,254.79 139.98,262.76 143.18,270.48 147.04,277.90 151.52,284.95 155.34,289.92"/>
        <lane id="i4toi3_1" index="1" disallow="pedestrian" speed="11.11" length="54.42" shape="132.34,241.33 133.10,247.08 134.96,255.47 137.54,263.65 140.82,271.58 144.79,279.20 149.39,286.44 153.42,291.68"/>
    </edge>
    <edge id="i4toi6" from="i4" to="i6" priority="-1" shape="130.00,230.00 130.38,221.28 131.52,212.64 133.41,204.12 136.03,195.80 139.37,187.74 143.40,180.00 148.08,172.64 153.40,165.72 159.29,159.29 165.72,153.40 172.64,148.08 180.00,143.40 187.74,139.37 195.80,136.03 204.12,133.41 212.64,131.52 221.28,130.38 230.00,130.00">
        <lane id="i4toi6_0" index="0" allow="pedestrian" speed="11.11" length="138.47" width="2.00" shape="126.52,218.42 127.38,211.91 129.35,203.03 132.08,194.36 135.56,185.96 139.76,177.90 144.64,170.23 150.18,163.02 156.32,156.32 163.02,150.18 170.23,144.64 177.90,139.76 185.96,135.56 194.36,132.08 203.03,129.35 211.91,127.38 218.42,126.52"/>
        <lane id="i4toi6_1" index="1" disallow="pedestrian" speed="11.11" length="138.47" shape="129.13,218.53 129.94,212.36 131.86,203.71 134.52,195.25 137.92,187.06 142.01,179.20 146.77,171.72 152.17,164.69 158.16,158.16 164.69,152.17 171.72,146.77 179.20,142.01 187.06,137.92 195.25,134.52 203.71,131.86 212.36,129.94 218.53,129.13"/>
    </edge>
    <edge id="i4too4" from="i4" to="o4" priority="-1">
        <lane id="i4too4_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="119.02,234.20 13.78,234.20"/>
        <lane id="i4too4_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="119.02,231.60 13.78,231.60"/>
    </edge>
    <edge id="i6toc" from="i6" to="c" priority="-1">
        <lane id="i6toc_0" index="0" allow="pedestrian" speed="11.11" length="77.37" width="2.00" shape="234.20,141.43 234.20,218.80"/>
        <lane id="i6toc_1" index="1" disallow="pedestrian" speed="11.11" length="77.37" shape="231.60,141.43 231.60,218.80"/>
    </edge>
    <edge id="i6toi4" from="i6" to="i4" priority="-1" shape="230.00,130.00 221.28,130.38 212.64,131.52 204.12,133.41 195.80,136.03 187.74,139.37 180.00,143.40 172.64,148.08 165.72,153.40 159.29,159.29 153.40,165.72 148.08,172.64 143.40,180.00 139.37,187.74 136.03,195.80 133.41,204.12 131.52,212.64 130.38,221.28 130.00,230.00">
        <lane id="i6toi4_0" index="0" allow="pedestrian" speed="11.11" length="129.86" width="2.00" shape="218.78,134.95 213.37,135.66 205.21,137.47 197.24,139.98 189.52,143.18 182.10,147.04 175.05,151.52 168.42,156.62 162.26,162.26 156.62,168.42 151.52,175.05 147.04,182.10 143.18,189.52 139.98,197.24 137.47,205.21 135.66,213.37 134.95,218.78"/>
        <lane id="i6toi4_1" index="1" disallow="pedestrian" speed="11.11" length="129.86" shape="218.67,132.34 212.92,133.10 204.53,134.96 196.35,137.54 188.42,140.82 180.80,144.79 173.56,149.39 166.75,154.63 160.42,160.42 154.63,166.75 149.39,173.56 144.79,180.80 140.82,188.42 137.54,196.35 134.96,204.53 133.10,212.92 132.34,218.67"/>
    </edge>
    <edge id="i6toi7" from="i6" to="i7" priority="-1" shape="230.00,130.00 238.72,130.38 247.36,131.52 255.88,133.41 264.20,136.03 272.26,139.37 280.00,143.40 287.36,148.08 294.28,153.40 300.71,159.29">
        <lane id="i6toi7_0" index="0" allow="pedestrian" speed="11.11" length="58.47" width="2.00" shape="241.58,126.52 248.09,127.38 256.97,129.35 265.64,132.08 274.04,135.56 282.10,139.76 289.77,144.64 295.61,149.12"/>
        <lane id="i6toi7_1" index="1" disallow="pedestrian" speed="11.11" length="58.47" shape="241.47,129.13 247.64,129.94 256.29,131.86 264.75,134.52 272.94,137.92 280.80,142.01 288.28,146.77 293.85,151.05"/>
    </edge>
    <edge id="i6too6" from="i6" to="o6" priority="-1">
        <lane id="i6too6_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="225.80,119.02 225.80,13.78"/>
        <lane id="i6too6_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="228.40,119.02 228.40,13.78"/>
    </edge>
    <edge id="i7toi0" from="i7" to="i0" priority="-1" shape="300.71,159.29 306.60,165.72 311.92,172.64 316.60,180.00 320.63,187.74 323.97,195.80 326.59,204.12 328.48,212.64 329.62,221.28 330.00,230.00">
        <lane id="i7toi0_0" index="0" allow="pedestrian" speed="11.11" length="58.47" width="2.00" shape="310.88,164.39 315.36,170.23 320.24,177.90 324.44,185.96 327.92,194.36 330.65,203.03 332.62,211.91 333.48,218.42"/>
        <lane id="i7toi0_1" index="1" disallow="pedestrian" speed="11.11" length="58.47" shape="308.95,166.15 313.23,171.72 317.99,179.20 322.08,187.06 325.48,195.25 328.14,203.71 330.06,212.36 330.87,218.53"/>
    </edge>
    <edge id="i7toi6" from="i7" to="i6" priority="-1" shape="300.71,159.29 294.28,153.40 287.36,148.08 280.00,143.40 272.26,139.37 264.20,136.03 255.88,133.41 247.36,131.52 238.72,130.38 230.00,130.00">
        <lane id="i7toi6_0" index="0" allow="pedestrian" speed="11.11" length="54.42" width="2.00" shape="289.92,155.34 284.95,151.52 277.90,147.04 270.48,143.18 262.76,139.98 254.79,137.47 246.63,135.66 241.22,134.95"/>
        <lane id="i7toi6_1" index="1" disallow="pedestrian" speed="11.11" length="54.42" shape="291.68,153.42 286.44,149.39 279.20,144.79 271.58,140.82 263.65,137.54 255.47,134.96 247.08,133.10 241.33,132.34"/>
    </edge>
    <edge id="i7too7" from="i7" to="o7" priority="-1">
        <lane id="i7too7_0" index="0" allow="pedestrian" speed="11.11" length="105.58" width="2.00" shape="305.26,148.80 379.91,74.15"/>
        <lane id="i7too7_1" index="1" disallow="pedestrian" speed="11.11" length="105.58" shape="307.10,150.64 381.75,75.98"/>
    </edge>
    <edge id="o0toi0" from="o0" to="i0" priority="-1">
        <lane id="o0toi0_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="446.22,234.20 340.98,234.20"/>
        <lane id="o0toi0_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="446.22,231.60 340.98,231.60"/>
    </edge>
    <edge id="o0too2" from="o0" to="o2" priority="-1" shape="460.00,230.00 397.39,381.15 396.28,383.53 394.98,385.79 393.47,387.94 391.79,389.94 389.94,391.79 387.94,393.47 385.79,394.98 383.53,396.28 381.15,397.39 230.00,460.00">
        <lane id="o0too2_0" index="0" allow="pedestrian" speed="11.11" length="325.48" width="2.00" shape="458.61,244.34 401.24,382.84 400.01,385.47 398.53,388.05 396.80,390.50 394.89,392.78 392.78,394.89 390.50,396.80 388.05,398.53 385.47,400.01 382.84,401.24 244.34,458.61"/>
        <lane id="o0too2_1" index="1" disallow="pedestrian" speed="11.11" length="325.48" shape="456.20,243.35 398.85,381.79 397.70,384.27 396.33,386.65 394.74,388.92 392.97,391.02 391.02,392.97 388.92,394.74 386.65,396.33 384.27,397.70 381.79,398.85 243.35,456.20"/>
    </edge>
    <edge id="o0too7" from="o0" to="o7" priority="-1">
        <lane id="o0too7_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="450.84,218.87 394.02,81.71"/>
        <lane id="o0too7_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="453.25,217.88 396.43,80.72"/>
    </edge>
    <edge id="o2toi2" from="o2" to="i2" priority="-1">
        <lane id="o2toi2_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="225.80,446.22 225.80,340.98"/>
        <lane id="o2toi2_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="228.40,446.22 228.40,340.98"/>
    </edge>
    <edge id="o2too0" from="o2" to="o0" priority="-1" shape="230.00,460.00 381.15,397.39 383.53,396.28 385.79,394.98 387.94,393.47 389.94,391.79 391.79,389.94 393.47,387.94 394.98,385.79 396.28,383.53 397.39,381.15 460.00,230.00">
        <lane id="o2too0_0" index="0" allow="pedestrian" speed="11.11" length="320.93" width="2.00" shape="241.13,450.85 379.46,393.54 381.59,392.55 383.53,391.43 385.38,390.14 387.10,388.69 388.69,387.10 390.14,385.38 391.43,383.53 392.55,381.59 393.54,379.46 450.85,241.13"/>
        <lane id="o2too0_1" index="1" disallow="pedestrian" speed="11.11" length="320.93" shape="242.12,453.25 380.51,395.93 382.79,394.86 384.93,393.63 386.96,392.20 388.86,390.61 390.61,388.86 392.20,386.96 393.63,384.93 394.86,382.79 395.93,380.51 453.25,242.12"/>
    </edge>
    <edge id="o2too3" from="o2" to="o3" priority="-1">
        <lane id="o2too3_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="215.66,458.61 78.50,401.78"/>
        <lane id="o2too3_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="216.65,456.20 79.49,399.38"/>
    </edge>
    <edge id="o3toi3" from="o3" to="i3" priority="-1">
        <lane id="o3toi3_0" index="0" allow="pedestrian" speed="11.11" length="105.58" width="2.00" shape="74.15,379.91 148.80,305.26"/>
        <lane id="o3toi3_1" index="1" disallow="pedestrian" speed="11.11" length="105.58" shape="75.98,381.75 150.64,307.10"/>
    </edge>
    <edge id="o3too2" from="o3" to="o2" priority="-1">
        <lane id="o3too2_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="81.71,394.02 218.87,450.84"/>
        <lane id="o3too2_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="80.72,396.43 217.88,453.25"/>
    </edge>
    <edge id="o3too4" from="o3" to="o4" priority="-1">
        <lane id="o3too4_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="58.22,381.50 1.39,244.34"/>
        <lane id="o3too4_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="60.62,380.51 3.80,243.35"/>
    </edge>
    <edge id="o4toi4" from="o4" to="i4" priority="-1">
        <lane id="o4toi4_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="13.78,225.80 119.02,225.80"/>
        <lane id="o4toi4_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="13.78,228.40 119.02,228.40"/>
    </edge>
    <edge id="o4too3" from="o4" to="o3" priority="-1">
        <lane id="o4too3_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="9.16,241.13 65.98,378.29"/>
        <lane id="o4too3_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="6.75,242.12 63.57,379.28"/>
    </edge>
    <edge id="o4too6" from="o4" to="o6" priority="-1" shape="0.00,230.00 62.61,78.85 63.72,76.47 65.02,74.21 66.53,72.06 68.21,70.06 70.06,68.21 72.06,66.53 74.21,65.02 76.47,63.72 78.85,62.61 230.00,0.00">
        <lane id="o4too6_0" index="0" allow="pedestrian" speed="11.11" length="325.48" width="2.00" shape="1.39,215.66 58.76,77.16 59.99,74.53 61.47,71.95 63.20,69.50 65.11,67.22 67.22,65.11 69.50,63.20 71.95,61.47 74.53,59.99 77.16,58.76 215.66,1.39"/>
        <lane id="o4too6_1" index="1" disallow="pedestrian" speed="11.11" length="325.48" shape="3.80,216.65 61.15,78.21 62.30,75.73 63.67,73.35 65.26,71.08 67.03,68.98 68.98,67.03 71.08,65.26 73.35,63.67 75.73,62.30 78.21,61.15 216.65,3.80"/>
    </edge>
    <edge id="o6toi6" from="o6" to="i6" priority="-1">
        <lane id="o6toi6_0" index="0" allow="pedestrian" speed="11.11" length="105.24" width="2.00" shape="234.20,13.78 234.20,119.02"/>
        <lane id="o6toi6_1" index="1" disallow="pedestrian" speed="11.11" length="105.24" shape="231.60,13.78 231.60,119.02"/>
    </edge>
    <edge id="o6too4" from="o6" to="o4" priority="-1" shape="230.00,0.00 78.85,62.61 76.47,63.72 74.21,65.02 72.06,66.53 70.06,68.21 68.21,70.06 66.53,72.06 65.02,74.21 63.72,76.47 62.61,78.85 0.00,230.00">
        <lane id="o6too4_0" index="0" allow="pedestrian" speed="11.11" length="320.93" width="2.00" shape="218.87,9.15 80.54,66.46 78.41,67.45 76.47,68.57 74.62,69.86 72.90,71.31 71.31,72.90 69.86,74.62 68.57,76.47 67.45,78.41 66.46,80.54 9.15,218.87"/>
        <lane id="o6too4_1" index="1" disallow="pedestrian" speed="11.11" length="320.93" shape="217.88,6.75 79.49,64.07 77.21,65.14 75.07,66.37 73.04,67.80 71.14,69.39 69.39,71.14 67.80,73.04 66.37,75.07 65.14,77.21 64.07,79.49 6.75,217.88"/>
    </edge>
    <edge id="o6too7" from="o6" to="o7" priority="-1">
        <lane id="o6too7_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="244.34,1.39 381.50,58.22"/>
        <lane id="o6too7_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="243.35,3.80 380.51,60.62"/>
    </edge>
    <edge id="o7toi7" from="o7" to="i7" priority="-1">
        <lane id="o7toi7_0" index="0" allow="pedestrian" speed="11.11" length="105.58" width="2.00" shape="385.85,80.09 311.20,154.74"/>
        <lane id="o7toi7_1" index="1" disallow="pedestrian" speed="11.11" length="105.58" shape="384.02,78.25 309.36,152.90"/>
    </edge>
    <edge id="o7too0" from="o7" to="o0" priority="-1">
        <lane id="o7too0_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="401.78,78.50 458.61,215.66"/>
        <lane id="o7too0_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="399.38,79.49 456.20,216.65"/>
    </edge>
    <edge id="o7too6" from="o7" to="o6" priority="-1">
        <lane id="o7too6_0" index="0" allow="pedestrian" speed="11.11" length="148.47" width="2.00" shape="378.29,65.98 241.13,9.16"/>
        <lane id="o7too6_1" index="1" disallow="pedestrian" speed="11.11" length="148.47" shape="379.28,63.57 242.12,6.75"/>
    </edge>

    <tlLogic id="c" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="i0" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="i2" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="i3" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>
    <tlLogic id="i4" type="static" programID="0" offset="0">
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="i6" type="static" programID="0" offset="0">
        <phase duration="10" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="10" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="i7" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="o0" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="o2" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="o3" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="o4" type="static" programID="0" offset="0">
        <phase duration="10" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="10" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="o6" type="static" programID="0" offset="0">
        <phase duration="10" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="10" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="o7" type="static" programID="0" offset="0">
        <phase duration="10" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="10" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="c" type="traffic_light" x="230.00" y="230.00" incLanes="i2toc_0 i2toc_1 i0toc_0 i0toc_1 i6toc_0 i6toc_1 i4toc_0 i4toc_1 :c_w1_0 :c_w2_0 :c_w3_0 :c_w0_0" intLanes=":c_12_0 :c_1_0 :c_13_0 :c_14_0 :c_4_0 :c_15_0 :c_16_0 :c_7_0 :c_17_0 :c_18_0 :c_10_0 :c_19_0 :c_c0_0 :c_c1_0 :c_c2_0 :c_c3_0" shape="224.80,241.20 235.20,241.20 235.87,237.87 236.70,236.70 237.87,235.87 239.37,235.37 241.20,235.20 241.20,224.80 237.87,224.13 236.70,223.30 235.87,222.13 235.37,220.63 235.20,218.80 224.80,218.80 224.13,222.13 223.30,223.30 222.13,224.13 220.63,224.63 218.80,224.80 218.80,235.20 222.13,235.87 223.30,236.70 224.13,237.87 224.63,239.37" radius="6.00">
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
    <junction id="i0" type="traffic_light" x="330.00" y="230.00" incLanes="o0toi0_0 o0toi0_1 i7toi0_0 i7toi0_1 ctoi0_0 ctoi0_1 i2toi0_0 i2toi0_1 :i0_w1_0 :i0_w2_0 :i0_w3_0 :i0_w0_0" intLanes=":i0_12_0 :i0_1_0 :i0_13_0 :i0_14_0 :i0_4_0 :i0_15_0 :i0_16_0 :i0_7_0 :i0_17_0 :i0_18_0 :i0_10_0 :i0_19_0 :i0_c0_0 :i0_c1_0 :i0_c2_0 :i0_c3_0" shape="340.98,235.20 340.98,224.80 337.75,224.09 336.53,223.19 335.58,221.94 334.90,220.34 334.48,218.37 324.05,218.83 323.79,222.15 323.07,223.31 321.96,224.14 320.46,224.63 318.57,224.80 318.57,235.20 321.96,235.86 323.07,236.69 323.79,237.85 324.12,239.35 324.05,241.17 334.48,241.63 334.90,239.66 335.58,238.06 336.53,236.81 337.75,235.91 339.23,235.38" radius="6.00">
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
    <junction id="i2" type="traffic_light" x="230.00" y="330.00" incLanes="o2toi2_0 o2toi2_1 i0toi2_0 i0toi2_1 ctoi2_0 ctoi2_1 i3toi2_0 i3toi2_1 :i2_w1_0 :i2_w2_0 :i2_w3_0 :i2_w0_0" intLanes=":i2_12_0 :i2_1_0 :i2_13_0 :i2_14_0 :i2_4_0 :i2_15_0 :i2_16_0 :i2_7_0 :i2_17_0 :i2_18_0 :i2_10_0 :i2_19_0 :i2_c0_0 :i2_c1_0 :i2_c2_0 :i2_c3_0" shape="224.80,340.98 235.20,340.98 235.91,337.75 236.81,336.53 238.06,335.58 239.66,334.90 241.63,334.48 241.17,324.05 237.85,323.79 236.69,323.07 235.86,321.96 235.37,320.46 235.20,318.57 224.80,318.57 224.14,321.96 223.31,323.07 222.15,323.79 220.65,324.12 218.83,324.05 218.37,334.48 220.34,334.90 221.94,335.58 223.19,336.53 224.09,337.75 224.62,339.23" radius="6.00">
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
    <junction id="i3" type="traffic_light" x="159.29" y="300.71" incLanes="i2toi3_0 i2toi3_1 i4toi3_0 i4toi3_1 o3toi3_0 o3toi3_1 :i3_w1_0 :i3_w2_0 :i3_w0_0" intLanes=":i3_6_0 :i3_1_0 :i3_2_0 :i3_7_0 :i3_8_0 :i3_9_0 :i3_c0_0 :i3_c1_0 :i3_c2_0" shape="163.71,311.62 170.76,303.92 167.26,301.20 164.70,299.13 162.71,297.29 160.87,295.30 158.80,292.74 156.08,289.24 148.38,296.29 149.89,299.21 150.04,300.61 149.80,301.96 149.15,303.28 148.09,304.55 155.45,311.91 158.04,310.20 159.39,309.96 160.79,310.11 162.23,310.66" radius="5.66">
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
    <junction id="i4" type="traffic_light" x="130.00" y="230.00" incLanes="i3toi4_0 i3toi4_1 ctoi4_0 ctoi4_1 i6toi4_0 i6toi4_1 o4toi4_0 o4toi4_1 :i4_w1_0 :i4_w2_0 :i4_w3_0 :i4_w0_0" intLanes=":i4_12_0 :i4_1_0 :i4_13_0 :i4_14_0 :i4_4_0 :i4_15_0 :i4_16_0 :i4_7_0 :i4_17_0 :i4_18_0 :i4_10_0 :i4_19_0 :i4_c0_0 :i4_c1_0 :i4_c2_0 :i4_c3_0" shape="125.52,241.63 135.95,241.17 136.21,237.85 136.93,236.69 138.04,235.86 139.54,235.37 141.43,235.20 141.43,224.80 138.04,224.14 136.93,223.31 136.21,222.15 135.88,220.65 135.95,218.83 125.52,218.37 125.10,220.34 124.42,221.94 123.47,223.19 122.25,224.09 120.77,224.62 119.02,224.80 119.02,235.20 122.25,235.91 123.47,236.81 124.42,238.06 125.10,239.66" radius="6.00">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="i6" type="traffic_light" x="230.00" y="130.00" incLanes="ctoi6_0 ctoi6_1 i7toi6_0 i7toi6_1 o6toi6_0 o6toi6_1 i4toi6_0 i4toi6_1 :i6_w1_0 :i6_w2_0 :i6_w3_0 :i6_w0_0" intLanes=":i6_12_0 :i6_1_0 :i6_13_0 :i6_14_0 :i6_4_0 :i6_15_0 :i6_16_0 :i6_7_0 :i6_17_0 :i6_18_0 :i6_10_0 :i6_19_0 :i6_c0_0 :i6_c1_0 :i6_c2_0 :i6_c3_0" shape="224.80,141.43 235.20,141.43 235.86,138.04 236.69,136.93 237.85,136.21 239.35,135.88 241.17,135.95 241.63,125.52 239.66,125.10 238.06,124.42 236.81,123.47 235.91,122.25 235.38,120.77 235.20,119.02 224.80,119.02 224.09,122.25 223.19,123.47 221.94,124.42 220.34,125.10 218.37,125.52 218.83,135.95 222.15,136.21 223.31,136.93 224.14,138.04 224.63,139.54" radius="6.00">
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
    <junction id="i7" type="traffic_light" x="300.71" y="159.29" incLanes="i0toi7_0 i0toi7_1 o7toi7_0 o7toi7_1 i6toi7_0 i6toi7_1 :i7_w1_0 :i7_w2_0 :i7_w0_0" intLanes=":i7_0_0 :i7_6_0 :i7_7_0 :i7_8_0 :i7_9_0 :i7_5_0 :i7_c0_0 :i7_c1_0 :i7_c2_0" shape="303.92,170.76 311.62,163.71 310.11,160.79 309.96,159.39 310.20,158.04 310.85,156.72 311.91,155.45 304.55,148.09 301.96,149.80 300.61,150.04 299.21,149.89 297.77,149.34 296.29,148.38 289.24,156.08 292.74,158.80 295.30,160.87 297.29,162.71 299.13,164.70 301.20,167.26" radius="5.66">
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
    <junction id="o0" type="traffic_light" x="460.00" y="230.00" incLanes="o7too0_0 o7too0_1 i0too0_0 i0too0_1 o2too0_0 o2too0_1 :o0_w1_0 :o0_w2_0 :o0_w0_0" intLanes=":o0_6_0 :o0_7_0 :o0_8_0 :o0_9_0 :o0_10_0 :o0_11_0 :o0_c0_0 :o0_c1_0 :o0_c2_0" shape="459.53,215.28 449.92,219.26 450.53,222.34 450.14,223.41 449.30,224.18 447.99,224.65 446.22,224.80 446.22,235.20 449.30,235.82 450.14,236.59 450.53,237.66 450.46,239.05 449.92,240.74 459.53,244.72 461.22,239.82 462.24,234.91 462.58,230.00 462.24,225.09 461.22,220.18" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o2" type="traffic_light" x="230.00" y="460.00" incLanes="o0too2_0 o0too2_1 i2too2_0 i2too2_1 o3too2_0 o3too2_1 :o2_w1_0 :o2_w2_0 :o2_w0_0" intLanes=":o2_6_0 :o2_7_0 :o2_8_0 :o2_9_0 :o2_10_0 :o2_11_0 :o2_c0_0 :o2_c1_0 :o2_c2_0" shape="244.72,459.53 240.74,449.92 237.66,450.53 236.59,450.14 235.82,449.30 235.35,447.99 235.20,446.22 224.80,446.22 224.18,449.30 223.41,450.14 222.34,450.53 220.95,450.46 219.26,449.92 215.28,459.53 220.18,461.22 225.09,462.24 230.00,462.58 234.91,462.24 239.82,461.22" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o3" type="traffic_light" x="67.37" y="392.63" incLanes="o2too3_0 o2too3_1 i3too3_0 i3too3_1 o4too3_0 o4too3_1 :o3_w1_0 :o3_w2_0 :o3_w0_0" intLanes=":o3_6_0 :o3_7_0 :o3_8_0 :o3_9_0 :o3_10_0 :o3_11_0 :o3_c0_0 :o3_c1_0 :o3_c2_0" shape="78.11,402.71 82.09,393.10 79.48,391.35 79.00,390.32 79.05,389.17 79.65,387.92 80.79,386.56 73.44,379.21 70.83,380.95 69.68,381.00 68.65,380.52 67.72,379.48 66.90,377.91 57.29,381.89 59.85,387.76 62.17,392.08 64.71,395.29 67.92,397.83 72.24,400.15" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o4" type="traffic_light" x="0.00" y="230.00" incLanes="o3too4_0 o3too4_1 i4too4_0 i4too4_1 o6too4_0 o6too4_1 :o4_w1_0 :o4_w2_0 :o4_w0_0" intLanes=":o4_6_0 :o4_7_0 :o4_8_0 :o4_9_0 :o4_10_0 :o4_11_0 :o4_c0_0 :o4_c1_0 :o4_c2_0" shape="0.47,244.72 10.08,240.74 9.47,237.66 9.86,236.59 10.70,235.82 12.01,235.35 13.78,235.20 13.78,224.80 10.70,224.18 9.86,223.41 9.47,222.34 9.54,220.95 10.08,219.26 0.47,215.28 -1.22,220.18 -2.24,225.09 -2.58,230.00 -2.24,234.91 -1.22,239.82" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o6" type="traffic_light" x="230.00" y="0.00" incLanes="i6too6_0 i6too6_1 o7too6_0 o7too6_1 o4too6_0 o4too6_1 :o6_w1_0 :o6_w2_0 :o6_w0_0" intLanes=":o6_6_0 :o6_7_0 :o6_8_0 :o6_9_0 :o6_10_0 :o6_11_0 :o6_c0_0 :o6_c1_0 :o6_c2_0" shape="224.80,13.78 235.20,13.78 235.82,10.70 236.59,9.86 237.66,9.47 239.05,9.54 240.74,10.08 244.72,0.47 239.82,-1.22 234.91,-2.24 230.00,-2.58 225.09,-2.24 220.18,-1.22 215.28,0.47 219.26,10.08 222.34,9.47 223.41,9.86 224.18,10.70 224.65,12.01" radius="6.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o7" type="traffic_light" x="392.63" y="67.37" incLanes="o0too7_0 o0too7_1 o6too7_0 o6too7_1 i7too7_0 i7too7_1 :o7_w1_0 :o7_w2_0 :o7_w0_0" intLanes=":o7_6_0 :o7_7_0 :o7_8_0 :o7_9_0 :o7_10_0 :o7_11_0 :o7_c0_0 :o7_c1_0 :o7_c2_0" shape="393.10,82.09 402.71,78.11 400.15,72.24 397.83,67.92 395.29,64.71 392.08,62.17 387.76,59.85 381.89,57.29 377.91,66.90 380.52,68.65 381.00,69.68 380.95,70.83 380.35,72.08 379.21,73.44 386.56,80.79 389.17,79.05 390.32,79.00 391.35,79.48 392.28,80.52" radius="6.00">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>

    <junction id=":c_12_0" type="internal" x="222.80" y="232.17" incLanes=":c_0_0" intLanes=":c_4_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":c_13_0" type="internal" x="229.11" y="236.24" incLanes=":c_2_0 i6toc_1" intLanes=":c_4_0 :c_5_0 :c_6_0 :c_7_0 :c_10_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_14_0" type="internal" x="232.17" y="237.20" incLanes=":c_3_0" intLanes=":c_7_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_15_0" type="internal" x="236.24" y="230.89" incLanes=":c_5_0 i4toc_1" intLanes=":c_1_0 :c_2_0 :c_7_0 :c_8_0 :c_9_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_16_0" type="internal" x="237.20" y="227.83" incLanes=":c_6_0" intLanes=":c_2_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_17_0" type="internal" x="230.89" y="223.76" incLanes=":c_8_0 i2toc_1" intLanes=":c_0_0 :c_1_0 :c_4_0 :c_5_0 :c_10_0 :c_11_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_18_0" type="internal" x="227.83" y="222.80" incLanes=":c_9_0" intLanes=":c_1_0 :c_5_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_19_0" type="internal" x="223.76" y="229.11" incLanes=":c_11_0 i0toc_1" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_7_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":i0_12_0" type="internal" x="331.87" y="237.61" incLanes=":i0_0_0" intLanes=":i0_4_0 :i0_8_0 :i0_c0_0 :i0_c3_0"/>
    <junction id=":i0_13_0" type="internal" x="336.42" y="230.89" incLanes=":i0_2_0 ctoi0_1" intLanes=":i0_4_0 :i0_5_0 :i0_6_0 :i0_7_0 :i0_10_0 :i0_11_0 :i0_c0_0 :i0_c1_0"/>
    <junction id=":i0_14_0" type="internal" x="337.04" y="227.78" incLanes=":i0_3_0" intLanes=":i0_7_0 :i0_11_0 :i0_c0_0 :i0_c1_0"/>
    <junction id=":i0_15_0" type="internal" x="330.76" y="223.74" incLanes=":i0_5_0 i2toi0_1" intLanes=":i0_1_0 :i0_2_0 :i0_7_0 :i0_8_0 :i0_9_0 :i0_10_0 :i0_c1_0 :i0_c2_0"/>
    <junction id=":i0_16_0" type="internal" x="327.58" y="222.76" incLanes=":i0_6_0" intLanes=":i0_2_0 :i0_10_0 :i0_c1_0 :i0_c2_0"/>
    <junction id=":i0_17_0" type="internal" x="323.79" y="229.11" incLanes=":i0_8_0 o0toi0_1" intLanes=":i0_0_0 :i0_1_0 :i0_4_0 :i0_5_0 :i0_10_0 :i0_11_0 :i0_c2_0 :i0_c3_0"/>
    <junction id=":i0_18_0" type="internal" x="322.57" y="232.15" incLanes=":i0_9_0" intLanes=":i0_1_0 :i0_5_0 :i0_c2_0 :i0_c3_0"/>
    <junction id=":i0_19_0" type="internal" x="328.95" y="236.37" incLanes=":i0_11_0 i7toi0_1" intLanes=":i0_1_0 :i0_2_0 :i0_3_0 :i0_4_0 :i0_7_0 :i0_8_0 :i0_c0_0 :i0_c3_0"/>
    <junction id=":i2_12_0" type="internal" x="222.39" y="331.87" incLanes=":i2_0_0" intLanes=":i2_4_0 :i2_8_0 :i2_c0_0 :i2_c3_0"/>
    <junction id=":i2_13_0" type="internal" x="229.11" y="336.42" incLanes=":i2_2_0 ctoi2_1" intLanes=":i2_4_0 :i2_5_0 :i2_6_0 :i2_7_0 :i2_10_0 :i2_11_0 :i2_c0_0 :i2_c1_0"/>
    <junction id=":i2_14_0" type="internal" x="232.22" y="337.04" incLanes=":i2_3_0" intLanes=":i2_7_0 :i2_11_0 :i2_c0_0 :i2_c1_0"/>
    <junction id=":i2_15_0" type="internal" x="236.26" y="330.76" incLanes=":i2_5_0 i3toi2_1" intLanes=":i2_1_0 :i2_2_0 :i2_7_0 :i2_8_0 :i2_9_0 :i2_10_0 :i2_c1_0 :i2_c2_0"/>
    <junction id=":i2_16_0" type="internal" x="237.24" y="327.58" incLanes=":i2_6_0" intLanes=":i2_2_0 :i2_10_0 :i2_c1_0 :i2_c2_0"/>
    <junction id=":i2_17_0" type="internal" x="230.89" y="323.79" incLanes=":i2_8_0 o2toi2_1" intLanes=":i2_0_0 :i2_1_0 :i2_4_0 :i2_5_0 :i2_10_0 :i2_11_0 :i2_c2_0 :i2_c3_0"/>
    <junction id=":i2_18_0" type="internal" x="227.85" y="322.57" incLanes=":i2_9_0" intLanes=":i2_1_0 :i2_5_0 :i2_c2_0 :i2_c3_0"/>
    <junction id=":i2_19_0" type="internal" x="223.63" y="328.95" incLanes=":i2_11_0 i0toi2_1" intLanes=":i2_1_0 :i2_2_0 :i2_3_0 :i2_4_0 :i2_7_0 :i2_8_0 :i2_c0_0 :i2_c3_0"/>
    <junction id=":i3_6_0" type="internal" x="156.22" y="307.03" incLanes=":i3_0_0" intLanes=":i3_3_0 :i3_c0_0 :i3_c2_0"/>
    <junction id=":i3_7_0" type="internal" x="156.00" y="296.11" incLanes=":i3_3_0 i2toi3_1" intLanes=":i3_0_0 :i3_1_0 :i3_5_0 :i3_c1_0 :i3_c2_0"/>
    <junction id=":i3_8_0" type="internal" x="153.06" y="297.29" incLanes=":i3_4_0" intLanes=":i3_1_0 :i3_c1_0 :i3_c2_0"/>
    <junction id=":i3_9_0" type="internal" x="164.76" y="304.50" incLanes=":i3_5_0" intLanes=":i3_1_0 :i3_2_0 :i3_3_0 :i3_c0_0 :i3_c2_0"/>
    <junction id=":i4_12_0" type="internal" x="122.96" y="232.22" incLanes=":i4_0_0" intLanes=":i4_4_0 :i4_8_0 :i4_c0_0 :i4_c3_0"/>
    <junction id=":i4_13_0" type="internal" x="129.24" y="236.26" incLanes=":i4_2_0 i6toi4_1" intLanes=":i4_4_0 :i4_5_0 :i4_6_0 :i4_7_0 :i4_10_0 :i4_11_0 :i4_c0_0 :i4_c1_0"/>
    <junction id=":i4_14_0" type="internal" x="132.42" y="237.24" incLanes=":i4_3_0" intLanes=":i4_7_0 :i4_11_0 :i4_c0_0 :i4_c1_0"/>
    <junction id=":i4_15_0" type="internal" x="136.21" y="230.89" incLanes=":i4_5_0 o4toi4_1" intLanes=":i4_1_0 :i4_2_0 :i4_7_0 :i4_8_0 :i4_9_0 :i4_10_0 :i4_c1_0 :i4_c2_0"/>
    <junction id=":i4_16_0" type="internal" x="137.43" y="227.85" incLanes=":i4_6_0" intLanes=":i4_2_0 :i4_10_0 :i4_c1_0 :i4_c2_0"/>
    <junction id=":i4_17_0" type="internal" x="131.05" y="223.63" incLanes=":i4_8_0 i3toi4_1" intLanes=":i4_0_0 :i4_1_0 :i4_4_0 :i4_5_0 :i4_10_0 :i4_11_0 :i4_c2_0 :i4_c3_0"/>
    <junction id=":i4_18_0" type="internal" x="128.13" y="222.39" incLanes=":i4_9_0" intLanes=":i4_1_0 :i4_5_0 :i4_c2_0 :i4_c3_0"/>
    <junction id=":i4_19_0" type="internal" x="123.58" y="229.11" incLanes=":i4_11_0 ctoi4_1" intLanes=":i4_1_0 :i4_2_0 :i4_3_0 :i4_4_0 :i4_7_0 :i4_8_0 :i4_c0_0 :i4_c3_0"/>
    <junction id=":i6_12_0" type="internal" x="222.76" y="132.42" incLanes=":i6_0_0" intLanes=":i6_4_0 :i6_8_0 :i6_c0_0 :i6_c3_0"/>
    <junction id=":i6_13_0" type="internal" x="229.11" y="136.21" incLanes=":i6_2_0 o6toi6_1" intLanes=":i6_4_0 :i6_5_0 :i6_6_0 :i6_7_0 :i6_10_0 :i6_11_0 :i6_c0_0 :i6_c1_0"/>
    <junction id=":i6_14_0" type="internal" x="232.15" y="137.43" incLanes=":i6_3_0" intLanes=":i6_7_0 :i6_11_0 :i6_c0_0 :i6_c1_0"/>
    <junction id=":i6_15_0" type="internal" x="236.37" y="131.05" incLanes=":i6_5_0 i4toi6_1" intLanes=":i6_1_0 :i6_2_0 :i6_7_0 :i6_8_0 :i6_9_0 :i6_10_0 :i6_c1_0 :i6_c2_0"/>
    <junction id=":i6_16_0" type="internal" x="237.61" y="128.13" incLanes=":i6_6_0" intLanes=":i6_2_0 :i6_10_0 :i6_c1_0 :i6_c2_0"/>
    <junction id=":i6_17_0" type="internal" x="230.89" y="123.58" incLanes=":i6_8_0 ctoi6_1" intLanes=":i6_0_0 :i6_1_0 :i6_4_0 :i6_5_0 :i6_10_0 :i6_11_0 :i6_c2_0 :i6_c3_0"/>
    <junction id=":i6_18_0" type="internal" x="227.78" y="122.96" incLanes=":i6_9_0" intLanes=":i6_1_0 :i6_5_0 :i6_c2_0 :i6_c3_0"/>
    <junction id=":i6_19_0" type="internal" x="223.74" y="129.24" incLanes=":i6_11_0 i7toi6_1" intLanes=":i6_1_0 :i6_2_0 :i6_3_0 :i6_4_0 :i6_7_0 :i6_8_0 :i6_c0_0 :i6_c3_0"/>
    <junction id=":i7_6_0" type="internal" x="304.00" y="163.89" incLanes=":i7_1_0 i6toi7_1" intLanes=":i7_3_0 :i7_4_0 :i7_5_0 :i7_c0_0 :i7_c1_0"/>
    <junction id=":i7_7_0" type="internal" x="306.94" y="162.71" incLanes=":i7_2_0" intLanes=":i7_5_0 :i7_c0_0 :i7_c1_0"/>
    <junction id=":i7_8_0" type="internal" x="295.24" y="155.50" incLanes=":i7_3_0" intLanes=":i7_0_0 :i7_1_0 :i7_5_0 :i7_c1_0 :i7_c2_0"/>
    <junction id=":i7_9_0" type="internal" x="303.78" y="152.97" incLanes=":i7_4_0" intLanes=":i7_1_0 :i7_c1_0 :i7_c2_0"/>
    <junction id=":o0_6_0" type="internal" x="457.40" y="239.51" incLanes=":o0_0_0" intLanes=":o0_3_0 :o0_c0_0 :o0_c2_0"/>
    <junction id=":o0_7_0" type="internal" x="457.74" y="223.90" incLanes=":o0_1_0 o2too0_1" intLanes=":o0_3_0 :o0_4_0 :o0_5_0 :o0_c0_0 :o0_c1_0"/>
    <junction id=":o0_8_0" type="internal" x="454.26" y="221.79" incLanes=":o0_2_0" intLanes=":o0_5_0 :o0_c0_0 :o0_c1_0"/>
    <junction id=":o0_9_0" type="internal" x="457.22" y="239.44" incLanes=":o0_3_0" intLanes=":o0_0_0 :o0_1_0 :o0_5_0 :o0_c1_0 :o0_c2_0"/>
    <junction id=":o0_10_0" type="internal" x="450.22" y="232.16" incLanes=":o0_4_0" intLanes=":o0_1_0 :o0_c1_0 :o0_c2_0"/>
    <junction id=":o0_11_0" type="internal" x="454.44" y="221.71" incLanes=":o0_5_0" intLanes=":o0_1_0 :o0_2_0 :o0_3_0 :o0_c0_0 :o0_c2_0"/>
    <junction id=":o2_6_0" type="internal" x="220.49" y="457.40" incLanes=":o2_0_0" intLanes=":o2_3_0 :o2_c0_0 :o2_c2_0"/>
    <junction id=":o2_7_0" type="internal" x="236.10" y="457.74" incLanes=":o2_1_0 o3too2_1" intLanes=":o2_3_0 :o2_4_0 :o2_5_0 :o2_c0_0 :o2_c1_0"/>
    <junction id=":o2_8_0" type="internal" x="238.21" y="454.26" incLanes=":o2_2_0" intLanes=":o2_5_0 :o2_c0_0 :o2_c1_0"/>
    <junction id=":o2_9_0" type="internal" x="220.56" y="457.22" incLanes=":o2_3_0" intLanes=":o2_0_0 :o2_1_0 :o2_5_0 :o2_c1_0 :o2_c2_0"/>
    <junction id=":o2_10_0" type="internal" x="227.84" y="450.22" incLanes=":o2_4_0" intLanes=":o2_1_0 :o2_c1_0 :o2_c2_0"/>
    <junction id=":o2_11_0" type="internal" x="238.28" y="454.44" incLanes=":o2_5_0" intLanes=":o2_1_0 :o2_2_0 :o2_3_0 :o2_c0_0 :o2_c2_0"/>
    <junction id=":o3_6_0" type="internal" x="62.46" y="384.07" incLanes=":o3_0_0" intLanes=":o3_3_0 :o3_c0_0 :o3_c2_0"/>
    <junction id=":o3_7_0" type="internal" x="73.55" y="395.78" incLanes=":o3_1_0 o4too3_1" intLanes=":o3_3_0 :o3_4_0 :o3_5_0 :o3_c0_0 :o3_c1_0"/>
    <junction id=":o3_8_0" type="internal" x="77.23" y="394.38" incLanes=":o3_2_0" intLanes=":o3_5_0 :o3_c0_0 :o3_c1_0"/>
    <junction id=":o3_9_0" type="internal" x="62.66" y="383.99" incLanes=":o3_3_0" intLanes=":o3_0_0 :o3_1_0 :o3_5_0 :o3_c1_0 :o3_c2_0"/>
    <junction id=":o3_10_0" type="internal" x="72.76" y="384.19" incLanes=":o3_4_0" intLanes=":o3_1_0 :o3_c1_0 :o3_c2_0"/>
    <junction id=":o3_11_0" type="internal" x="77.12" y="394.65" incLanes=":o3_5_0" intLanes=":o3_1_0 :o3_2_0 :o3_3_0 :o3_c0_0 :o3_c2_0"/>
    <junction id=":o4_6_0" type="internal" x="2.60" y="220.49" incLanes=":o4_0_0" intLanes=":o4_3_0 :o4_c0_0 :o4_c2_0"/>
    <junction id=":o4_7_0" type="internal" x="2.26" y="236.10" incLanes=":o4_1_0 o6too4_1" intLanes=":o4_3_0 :o4_4_0 :o4_5_0 :o4_c0_0 :o4_c1_0"/>
    <junction id=":o4_8_0" type="internal" x="5.74" y="238.21" incLanes=":o4_2_0" intLanes=":o4_5_0 :o4_c0_0 :o4_c1_0"/>
    <junction id=":o4_9_0" type="internal" x="2.78" y="220.56" incLanes=":o4_3_0" intLanes=":o4_0_0 :o4_1_0 :o4_5_0 :o4_c1_0 :o4_c2_0"/>
    <junction id=":o4_10_0" type="internal" x="9.78" y="227.84" incLanes=":o4_4_0" intLanes=":o4_1_0 :o4_c1_0 :o4_c2_0"/>
    <junction id=":o4_11_0" type="internal" x="5.56" y="238.29" incLanes=":o4_5_0" intLanes=":o4_1_0 :o4_2_0 :o4_3_0 :o4_c0_0 :o4_c2_0"/>
    <junction id=":o6_6_0" type="internal" x="221.79" y="5.74" incLanes=":o6_0_0" intLanes=":o6_3_0 :o6_c0_0 :o6_c2_0"/>
    <junction id=":o6_7_0" type="internal" x="239.44" y="2.78" incLanes=":o6_1_0" intLanes=":o6_3_0 :o6_4_0 :o6_5_0 :o6_c0_0 :o6_c1_0"/>
    <junction id=":o6_8_0" type="internal" x="232.16" y="9.78" incLanes=":o6_2_0" intLanes=":o6_5_0 :o6_c0_0 :o6_c1_0"/>
    <junction id=":o6_9_0" type="internal" x="221.72" y="5.56" incLanes=":o6_3_0" intLanes=":o6_0_0 :o6_1_0 :o6_5_0 :o6_c1_0 :o6_c2_0"/>
    <junction id=":o6_10_0" type="internal" x="239.51" y="2.60" incLanes=":o6_4_0" intLanes=":o6_1_0 :o6_c1_0 :o6_c2_0"/>
    <junction id=":o6_11_0" type="internal" x="223.90" y="2.26" incLanes=":o6_5_0 o7too6_1" intLanes=":o6_1_0 :o6_2_0 :o6_3_0 :o6_c0_0 :o6_c2_0"/>
    <junction id=":o7_6_0" type="internal" x="387.24" y="75.81" incLanes=":o7_0_0" intLanes=":o7_3_0 :o7_c0_0 :o7_c2_0"/>
    <junction id=":o7_7_0" type="internal" x="382.88" y="65.35" incLanes=":o7_1_0" intLanes=":o7_3_0 :o7_4_0 :o7_5_0 :o7_c0_0 :o7_c1_0"/>
    <junction id=":o7_8_0" type="internal" x="397.54" y="75.93" incLanes=":o7_2_0" intLanes=":o7_5_0 :o7_c0_0 :o7_c1_0"/>
    <junction id=":o7_9_0" type="internal" x="386.45" y="64.22" incLanes=":o7_3_0 o0too7_1" intLanes=":o7_0_0 :o7_1_0 :o7_5_0 :o7_c1_0 :o7_c2_0"/>
    <junction id=":o7_10_0" type="internal" x="382.77" y="65.62" incLanes=":o7_4_0" intLanes=":o7_1_0 :o7_c1_0 :o7_c2_0"/>
    <junction id=":o7_11_0" type="internal" x="397.34" y="76.01" incLanes=":o7_5_0" intLanes=":o7_1_0 :o7_2_0 :o7_3_0 :o7_c0_0 :o7_c2_0"/>

    <connection from="ctoi0" to="i0toi7" fromLane="1" toLane="1" via=":i0_6_0" tl="i0" linkIndex="6" dir="r" state="o"/>
    <connection from="ctoi0" to="i0too0" fromLane="1" toLane="1" via=":i0_7_0" tl="i0" linkIndex="7" dir="s" state="o"/>
    <connection from="ctoi0" to="i0toi2" fromLane="1" toLane="1" via=":i0_8_0" tl="i0" linkIndex="8" dir="l" state="o"/>
    <connection from="ctoi2" to="i2toi0" fromLane="1" toLane="1" via=":i2_6_0" tl="i2" linkIndex="6" dir="r" state="o"/>
    <connection from="ctoi2" to="i2too2" fromLane="1" toLane="1" via=":i2_7_0" tl="i2" linkIndex="7" dir="s" state="o"/>
    <connection from="ctoi2" to="i2toi3" fromLane="1" toLane="1" via=":i2_8_0" tl="i2" linkIndex="8" dir="l" state="o"/>
    <connection from="ctoi4" to="i4toi3" fromLane="1" toLane="1" via=":i4_3_0" tl="i4" linkIndex="3" dir="r" state="o"/>
    <connection from="ctoi4" to="i4too4" fromLane="1" toLane="1" via=":i4_4_0" tl="i4" linkIndex="4" dir="s" state="o"/>
    <connection from="ctoi4" to="i4toi6" fromLane="1" toLane="1" via=":i4_5_0" tl="i4" linkIndex="5" dir="l" state="o"/>
    <connection from="ctoi6" to="i6toi4" fromLane="1" toLane="1" via=":i6_0_0" tl="i6" linkIndex="0" dir="r" state="o"/>
    <connection from="ctoi6" to="i6too6" fromLane="1" toLane="1" via=":i6_1_0" tl="i6" linkIndex="1" dir="s" state="o"/>
    <connection from="ctoi6" to="i6toi7" fromLane="1" toLane="1" via=":i6_2_0" tl="i6" linkIndex="2" dir="l" state="o"/>
    <connection from="i0toc" to="ctoi2" fromLane="1" toLane="1" via=":c_3_0" tl="c" linkIndex="3" dir="r" state="o"/>
    <connection from="i0toc" to="ctoi4" fromLane="1" toLane="1" via=":c_4_0" tl="c" linkIndex="4" dir="s" state="o"/>
    <connection from="i0toc" to="ctoi6" fromLane="1" toLane="1" via=":c_5_0" tl="c" linkIndex="5" dir="l" state="o"/>
    <connection from="i0toi2" to="i2too2" fromLane="1" toLane="1" via=":i2_3_0" tl="i2" linkIndex="3" dir="r" state="o"/>
    <connection from="i0toi2" to="i2toi3" fromLane="1" toLane="1" via=":i2_4_0" tl="i2" linkIndex="4" dir="s" state="o"/>
    <connection from="i0toi2" to="i2toc" fromLane="1" toLane="1" via=":i2_5_0" tl="i2" linkIndex="5" dir="l" state="o"/>
    <connection from="i0toi7" to="i7toi6" fromLane="1" toLane="1" via=":i7_0_0" tl="i7" linkIndex="0" dir="s" state="o"/>
    <connection from="i0toi7" to="i7too7" fromLane="1" toLane="1" via=":i7_1_0" tl="i7" linkIndex="1" dir="l" state="o"/>
    <connection from="i0too0" to="o0too7" fromLane="1" toLane="1" via=":o0_2_0" tl="o0" linkIndex="2" dir="r" state="o"/>
    <connection from="i0too0" to="o0too2" fromLane="1" toLane="1" via=":o0_3_0" tl="o0" linkIndex="3" dir="l" state="o"/>
    <connection from="i2toc" to="ctoi4" fromLane="1" toLane="1" via=":c_0_0" tl="c" linkIndex="0" dir="r" state="o"/>
    <connection from="i2toc" to="ctoi6" fromLane="1" toLane="1" via=":c_1_0" tl="c" linkIndex="1" dir="s" state="o"/>
    <connection from="i2toc" to="ctoi0" fromLane="1" toLane="1" via=":c_2_0" tl="c" linkIndex="2" dir="l" state="o"/>
    <connection from="i2toi0" to="i0toc" fromLane="1" toLane="1" via=":i0_9_0" tl="i0" linkIndex="9" dir="r" state="o"/>
    <connection from="i2toi0" to="i0toi7" fromLane="1" toLane="1" via=":i0_10_0" tl="i0" linkIndex="10" dir="s" state="o"/>
    <connection from="i2toi0" to="i0too0" fromLane="1" toLane="1" via=":i0_11_0" tl="i0" linkIndex="11" dir="l" state="o"/>
    <connection from="i2toi3" to="i3too3" fromLane="1" toLane="1" via=":i3_0_0" tl="i3" linkIndex="0" dir="r" state="o"/>
    <connection from="i2toi3" to="i3toi4" fromLane="1" toLane="1" via=":i3_1_0" tl="i3" linkIndex="1" dir="s" state="o"/>
    <connection from="i2too2" to="o2too0" fromLane="1" toLane="1" via=":o2_2_0" tl="o2" linkIndex="2" dir="r" state="o"/>
    <connection from="i2too2" to="o2too3" fromLane="1" toLane="1" via=":o2_3_0" tl="o2" linkIndex="3" dir="l" state="o"/>
    <connection from="i3toi2" to="i2toc" fromLane="1" toLane="1" via=":i2_9_0" tl="i2" linkIndex="9" dir="r" state="o"/>
    <connection from="i3toi2" to="i2toi0" fromLane="1" toLane="1" via=":i2_10_0" tl="i2" linkIndex="10" dir="s" state="o"/>
    <connection from="i3toi2" to="i2too2" fromLane="1" toLane="1" via=":i2_11_0" tl="i2" linkIndex="11" dir="l" state="o"/>
    <connection from="i3toi4" to="i4too4" fromLane="1" toLane="1" via=":i4_0_0" tl="i4" linkIndex="0" dir="r" state="o"/>
    <connection from="i3toi4" to="i4toi6" fromLane="1" toLane="1" via=":i4_1_0" tl="i4" linkIndex="1" dir="s" state="o"/>
    <connection from="i3toi4" to="i4toc" fromLane="1" toLane="1" via=":i4_2_0" tl="i4" linkIndex="2" dir="l" state="o"/>
    <connection from="i3too3" to="o3too2" fromLane="1" toLane="1" via=":o3_2_0" tl="o3" linkIndex="2" dir="r" state="o"/>
    <connection from="i3too3" to="o3too4" fromLane="1" toLane="1" via=":o3_3_0" tl="o3" linkIndex="3" dir="l" state="o"/>
    <connection from="i4toc" to="ctoi6" fromLane="1" toLane="1" via=":c_9_0" tl="c" linkIndex="9" dir="r" state="o"/>
    <connection from="i4toc" to="ctoi0" fromLane="1" toLane="1" via=":c_10_0" tl="c" linkIndex="10" dir="s" state="o"/>
    <connection from="i4toc" to="ctoi2" fromLane="1" toLane="1" via=":c_11_0" tl="c" linkIndex="11" dir="l" state="o"/>
    <connection from="i4toi3" to="i3toi2" fromLane="1" toLane="1" via=":i3_2_0" tl="i3" linkIndex="2" dir="s" state="o"/>
    <connection from="i4toi3" to="i3too3" fromLane="1" toLane="1" via=":i3_3_0" tl="i3" linkIndex="3" dir="l" state="o"/>
    <connection from="i4toi6" to="i6too6" fromLane="1" toLane="1" via=":i6_9_0" tl="i6" linkIndex="9" dir="r" state="o"/>
    <connection from="i4toi6" to="i6toi7" fromLane="1" toLane="1" via=":i6_10_0" tl="i6" linkIndex="10" dir="s" state="o"/>
    <connection from="i4toi6" to="i6toc" fromLane="1" toLane="1" via=":i6_11_0" tl="i6" linkIndex="11" dir="l" state="o"/>
    <connection from="i4too4" to="o4too3" fromLane="1" toLane="1" via=":o4_2_0" tl="o4" linkIndex="2" dir="r" state="o"/>
    <connection from="i4too4" to="o4too6" fromLane="1" toLane="1" via=":o4_3_0" tl="o4" linkIndex="3" dir="l" state="o"/>
    <connection from="i6toc" to="ctoi0" fromLane="1" toLane="1" via=":c_6_0" tl="c" linkIndex="6" dir="r" state="o"/>
    <connection from="i6toc" to="ctoi2" fromLane="1" toLane="1" via=":c_7_0" tl="c" linkIndex="7" dir="s" state="o"/>
    <connection from="i6toc" to="ctoi4" fromLane="1" toLane="1" via=":c_8_0" tl="c" linkIndex="8" dir="l" state="o"/>
    <connection from="i6toi4" to="i4toc" fromLane="1" toLane="1" via=":i4_6_0" tl="i4" linkIndex="6" dir="r" state="o"/>
    <connection from="i6toi4" to="i4toi3" fromLane="1" toLane="1" via=":i4_7_0" tl="i4" linkIndex="7" dir="s" state="o"/>
    <connection from="i6toi4" to="i4too4" fromLane="1" toLane="1" via=":i4_8_0" tl="i4" linkIndex="8" dir="l" state="o"/>
    <connection from="i6toi7" to="i7too7" fromLane="1" toLane="1" via=":i7_4_0" tl="i7" linkIndex="4" dir="r" state="o"/>
    <connection from="i6toi7" to="i7toi0" fromLane="1" toLane="1" via=":i7_5_0" tl="i7" linkIndex="5" dir="s" state="o"/>
    <connection from="i6too6" to="o6too4" fromLane="1" toLane="1" via=":o6_0_0" tl="o6" linkIndex="0" dir="r" state="o"/>
    <connection from="i6too6" to="o6too7" fromLane="1" toLane="1" via=":o6_1_0" tl="o6" linkIndex="1" dir="l" state="o"/>
    <connection from="i7toi0" to="i0too0" fromLane="1" toLane="1" via=":i0_3_0" tl="i0" linkIndex="3" dir="r" state="o"/>
    <connection from="i7toi0" to="i0toi2" fromLane="1" toLane="1" via=":i0_4_0" tl="i0" linkIndex="4" dir="s" state="o"/>
    <connection from="i7toi0" to="i0toc" fromLane="1" toLane="1" via=":i0_5_0" tl="i0" linkIndex="5" dir="l" state="o"/>
    <connection from="i7toi6" to="i6toc" fromLane="1" toLane="1" via=":i6_3_0" tl="i6" linkIndex="3" dir="r" state="o"/>
    <connection from="i7toi6" to="i6toi4" fromLane="1" toLane="1" via=":i6_4_0" tl="i6" linkIndex="4" dir="s" state="o"/>
    <connection from="i7toi6" to="i6too6" fromLane="1" toLane="1" via=":i6_5_0" tl="i6" linkIndex="5" dir="l" state="o"/>
    <connection from="i7too7" to="o7too6" fromLane="1" toLane="1" via=":o7_4_0" tl="o7" linkIndex="4" dir="r" state="o"/>
    <connection from="i7too7" to="o7too0" fromLane="1" toLane="1" via=":o7_5_0" tl="o7" linkIndex="5" dir="l" state="o"/>
    <connection from="o0toi0" to="i0toi2" fromLane="1" toLane="1" via=":i0_0_0" tl="i0" linkIndex="0" dir="r" state="o"/>
    <connection from="o0toi0" to="i0toc" fromLane="1" toLane="1" via=":i0_1_0" tl="i0" linkIndex="1" dir="s" state="o"/>
    <connection from="o0toi0" to="i0toi7" fromLane="1" toLane="1" via=":i0_2_0" tl="i0" linkIndex="2" dir="l" state="o"/>
    <connection from="o0too2" to="o2too3" fromLane="1" toLane="1" via=":o2_0_0" tl="o2" linkIndex="0" dir="L" state="o"/>
    <connection from="o0too2" to="o2toi2" fromLane="1" toLane="1" via=":o2_1_0" tl="o2" linkIndex="1" dir="l" state="o"/>
    <connection from="o0too7" to="o7toi7" fromLane="1" toLane="1" via=":o7_0_0" tl="o7" linkIndex="0" dir="r" state="o"/>
    <connection from="o0too7" to="o7too6" fromLane="1" toLane="1" via=":o7_1_0" tl="o7" linkIndex="1" dir="R" state="o"/>
    <connection from="o2toi2" to="i2toi3" fromLane="1" toLane="1" via=":i2_0_0" tl="i2" linkIndex="0" dir="r" state="o"/>
    <connection from="o2toi2" to="i2toc" fromLane="1" toLane="1" via=":i2_1_0" tl="i2" linkIndex="1" dir="s" state="o"/>
    <connection from="o2toi2" to="i2toi0" fromLane="1" toLane="1" via=":i2_2_0" tl="i2" linkIndex="2" dir="l" state="o"/>
    <connection from="o2too0" to="o0toi0" fromLane="1" toLane="1" via=":o0_4_0" tl="o0" linkIndex="4" dir="r" state="o"/>
    <connection from="o2too0" to="o0too7" fromLane="1" toLane="1" via=":o0_5_0" tl="o0" linkIndex="5" dir="R" state="o"/>
    <connection from="o2too3" to="o3too4" fromLane="1" toLane="1" via=":o3_0_0" tl="o3" linkIndex="0" dir="L" state="o"/>
    <connection from="o2too3" to="o3toi3" fromLane="1" toLane="1" via=":o3_1_0" tl="o3" linkIndex="1" dir="l" state="o"/>
    <connection from="o3toi3" to="i3toi4" fromLane="1" toLane="1" via=":i3_4_0" tl="i3" linkIndex="4" dir="r" state="o"/>
    <connection from="o3toi3" to="i3toi2" fromLane="1" toLane="1" via=":i3_5_0" tl="i3" linkIndex="5" dir="l" state="o"/>
    <connection from="o3too2" to="o2toi2" fromLane="1" toLane="1" via=":o2_4_0" tl="o2" linkIndex="4" dir="r" state="o"/>
    <connection from="o3too2" to="o2too0" fromLane="1" toLane="1" via=":o2_5_0" tl="o2" linkIndex="5" dir="R" state="o"/>
    <connection from="o3too4" to="o4too6" fromLane="1" toLane="1" via=":o4_0_0" tl="o4" linkIndex="0" dir="L" state="o"/>
    <connection from="o3too4" to="o4toi4" fromLane="1" toLane="1" via=":o4_1_0" tl="o4" linkIndex="1" dir="l" state="o"/>
    <connection from="o4toi4" to="i4toi6" fromLane="1" toLane="1" via=":i4_9_0" tl="i4" linkIndex="9" dir="r" state="o"/>
    <connection from="o4toi4" to="i4toc" fromLane="1" toLane="1" via=":i4_10_0" tl="i4" linkIndex="10" dir="s" state="o"/>
    <connection from="o4toi4" to="i4toi3" fromLane="1" toLane="1" via=":i4_11_0" tl="i4" linkIndex="11" dir="l" state="o"/>
    <connection from="o4too3" to="o3toi3" fromLane="1" toLane="1" via=":o3_4_0" tl="o3" linkIndex="4" dir="r" state="o"/>
    <connection from="o4too3" to="o3too2" fromLane="1" toLane="1" via=":o3_5_0" tl="o3" linkIndex="5" dir="R" state="o"/>
    <connection from="o4too6" to="o6too7" fromLane="1" toLane="1" via=":o6_4_0" tl="o6" linkIndex="4" dir="L" state="o"/>
    <connection from="o4too6" to="o6toi6" fromLane="1" toLane="1" via=":o6_5_0" tl="o6" linkIndex="5" dir="l" state="o"/>
    <connection from="o6toi6" to="i6toi7" fromLane="1" toLane="1" via=":i6_6_0" tl="i6" linkIndex="6" dir="r" state="o"/>
    <connection from="o6toi6" to="i6toc" fromLane="1" toLane="1" via=":i6_7_0" tl="i6" linkIndex="7" dir="s" state="o"/>
    <connection from="o6toi6" to="i6toi4" fromLane="1" toLane="1" via=":i6_8_0" tl="i6" linkIndex="8" dir="l" state="o"/>
    <connection from="o6too4" to="o4toi4" fromLane="1" toLane="1" via=":o4_4_0" tl="o4" linkIndex="4" dir="r" state="o"/>
    <connection from="o6too4" to="o4too3" fromLane="1" toLane="1" via=":o4_5_0" tl="o4" linkIndex="5" dir="R" state="o"/>
    <connection from="o6too7" to="o7too0" fromLane="1" toLane="1" via=":o7_2_0" tl="o7" linkIndex="2" dir="L" state="o"/>
    <connection from="o6too7" to="o7toi7" fromLane="1" toLane="1" via=":o7_3_0" tl="o7" linkIndex="3" dir="l" state="o"/>
    <connection from="o7toi7" to="i7toi0" fromLane="1" toLane="1" via=":i7_2_0" tl="i7" linkIndex="2" dir="r" state="o"/>
    <connection from="o7toi7" to="i7toi6" fromLane="1" toLane="1" via=":i7_3_0" tl="i7" linkIndex="3" dir="l" state="o"/>
    <connection from="o7too0" to="o0too2" fromLane="1" toLane="1" via=":o0_0_0" tl="o0" linkIndex="0" dir="L" state="o"/>
    <connection from="o7too0" to="o0toi0" fromLane="1" toLane="1" via=":o0_1_0" tl="o0" linkIndex="1" dir="l" state="o"/>
    <connection from="o7too6" to="o6toi6" fromLane="1" toLane="1" via=":o6_2_0" tl="o6" linkIndex="2" dir="r" state="o"/>
    <connection from="o7too6" to="o6too4" fromLane="1" toLane="1" via=":o6_3_0" tl="o6" linkIndex="3" dir="R" state="o"/>

    <connection from=":c_0" to="ctoi4" fromLane="0" toLane="1" via=":c_12_0" dir="r" state="m"/>
    <connection from=":c_12" to="ctoi4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_1" to="ctoi6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_2" to="ctoi0" fromLane="0" toLane="1" via=":c_13_0" dir="l" state="m"/>
    <connection from=":c_13" to="ctoi0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_3" to="ctoi2" fromLane="0" toLane="1" via=":c_14_0" dir="r" state="m"/>
    <connection from=":c_14" to="ctoi2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_4" to="ctoi4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_5" to="ctoi6" fromLane="0" toLane="1" via=":c_15_0" dir="l" state="m"/>
    <connection from=":c_15" to="ctoi6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_6" to="ctoi0" fromLane="0" toLane="1" via=":c_16_0" dir="r" state="m"/>
    <connection from=":c_16" to="ctoi0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_7" to="ctoi2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_8" to="ctoi4" fromLane="0" toLane="1" via=":c_17_0" dir="l" state="m"/>
    <connection from=":c_17" to="ctoi4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_9" to="ctoi6" fromLane="0" toLane="1" via=":c_18_0" dir="r" state="m"/>
    <connection from=":c_18" to="ctoi6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_10" to="ctoi0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_11" to="ctoi2" fromLane="0" toLane="1" via=":c_19_0" dir="l" state="m"/>
    <connection from=":c_19" to="ctoi2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i0_0" to="i0toi2" fromLane="0" toLane="1" via=":i0_12_0" dir="r" state="m"/>
    <connection from=":i0_12" to="i0toi2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i0_1" to="i0toc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i0_2" to="i0toi7" fromLane="0" toLane="1" via=":i0_13_0" dir="l" state="m"/>
    <connection from=":i0_13" to="i0toi7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i0_3" to="i0too0" fromLane="0" toLane="1" via=":i0_14_0" dir="r" state="m"/>
    <connection from=":i0_14" to="i0too0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i0_4" to="i0toi2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i0_5" to="i0toc" fromLane="0" toLane="1" via=":i0_15_0" dir="l" state="m"/>
    <connection from=":i0_15" to="i0toc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i0_6" to="i0toi7" fromLane="0" toLane="1" via=":i0_16_0" dir="r" state="m"/>
    <connection from=":i0_16" to="i0toi7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i0_7" to="i0too0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i0_8" to="i0toi2" fromLane="0" toLane="1" via=":i0_17_0" dir="l" state="m"/>
    <connection from=":i0_17" to="i0toi2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i0_9" to="i0toc" fromLane="0" toLane="1" via=":i0_18_0" dir="r" state="m"/>
    <connection from=":i0_18" to="i0toc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i0_10" to="i0toi7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i0_11" to="i0too0" fromLane="0" toLane="1" via=":i0_19_0" dir="l" state="m"/>
    <connection from=":i0_19" to="i0too0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i2_0" to="i2toi3" fromLane="0" toLane="1" via=":i2_12_0" dir="r" state="m"/>
    <connection from=":i2_12" to="i2toi3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i2_1" to="i2toc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i2_2" to="i2toi0" fromLane="0" toLane="1" via=":i2_13_0" dir="l" state="m"/>
    <connection from=":i2_13" to="i2toi0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i2_3" to="i2too2" fromLane="0" toLane="1" via=":i2_14_0" dir="r" state="m"/>
    <connection from=":i2_14" to="i2too2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i2_4" to="i2toi3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i2_5" to="i2toc" fromLane="0" toLane="1" via=":i2_15_0" dir="l" state="m"/>
    <connection from=":i2_15" to="i2toc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i2_6" to="i2toi0" fromLane="0" toLane="1" via=":i2_16_0" dir="r" state="m"/>
    <connection from=":i2_16" to="i2toi0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i2_7" to="i2too2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i2_8" to="i2toi3" fromLane="0" toLane="1" via=":i2_17_0" dir="l" state="m"/>
    <connection from=":i2_17" to="i2toi3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i2_9" to="i2toc" fromLane="0" toLane="1" via=":i2_18_0" dir="r" state="m"/>
    <connection from=":i2_18" to="i2toc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i2_10" to="i2toi0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i2_11" to="i2too2" fromLane="0" toLane="1" via=":i2_19_0" dir="l" state="m"/>
    <connection from=":i2_19" to="i2too2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i3_0" to="i3too3" fromLane="0" toLane="1" via=":i3_6_0" dir="r" state="m"/>
    <connection from=":i3_6" to="i3too3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i3_1" to="i3toi4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i3_2" to="i3toi2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i3_3" to="i3too3" fromLane="0" toLane="1" via=":i3_7_0" dir="l" state="m"/>
    <connection from=":i3_7" to="i3too3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i3_4" to="i3toi4" fromLane="0" toLane="1" via=":i3_8_0" dir="r" state="m"/>
    <connection from=":i3_8" to="i3toi4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i3_5" to="i3toi2" fromLane="0" toLane="1" via=":i3_9_0" dir="l" state="m"/>
    <connection from=":i3_9" to="i3toi2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i4_0" to="i4too4" fromLane="0" toLane="1" via=":i4_12_0" dir="r" state="m"/>
    <connection from=":i4_12" to="i4too4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i4_1" to="i4toi6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i4_2" to="i4toc" fromLane="0" toLane="1" via=":i4_13_0" dir="l" state="m"/>
    <connection from=":i4_13" to="i4toc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i4_3" to="i4toi3" fromLane="0" toLane="1" via=":i4_14_0" dir="r" state="m"/>
    <connection from=":i4_14" to="i4toi3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i4_4" to="i4too4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i4_5" to="i4toi6" fromLane="0" toLane="1" via=":i4_15_0" dir="l" state="m"/>
    <connection from=":i4_15" to="i4toi6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i4_6" to="i4toc" fromLane="0" toLane="1" via=":i4_16_0" dir="r" state="m"/>
    <connection from=":i4_16" to="i4toc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i4_7" to="i4toi3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i4_8" to="i4too4" fromLane="0" toLane="1" via=":i4_17_0" dir="l" state="m"/>
    <connection from=":i4_17" to="i4too4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i4_9" to="i4toi6" fromLane="0" toLane="1" via=":i4_18_0" dir="r" state="m"/>
    <connection from=":i4_18" to="i4toi6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i4_10" to="i4toc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i4_11" to="i4toi3" fromLane="0" toLane="1" via=":i4_19_0" dir="l" state="m"/>
    <connection from=":i4_19" to="i4toi3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i6_0" to="i6toi4" fromLane="0" toLane="1" via=":i6_12_0" dir="r" state="m"/>
    <connection from=":i6_12" to="i6toi4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i6_1" to="i6too6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i6_2" to="i6toi7" fromLane="0" toLane="1" via=":i6_13_0" dir="l" state="m"/>
    <connection from=":i6_13" to="i6toi7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i6_3" to="i6toc" fromLane="0" toLane="1" via=":i6_14_0" dir="r" state="m"/>
    <connection from=":i6_14" to="i6toc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i6_4" to="i6toi4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i6_5" to="i6too6" fromLane="0" toLane="1" via=":i6_15_0" dir="l" state="m"/>
    <connection from=":i6_15" to="i6too6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i6_6" to="i6toi7" fromLane="0" toLane="1" via=":i6_16_0" dir="r" state="m"/>
    <connection from=":i6_16" to="i6toi7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i6_7" to="i6toc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i6_8" to="i6toi4" fromLane="0" toLane="1" via=":i6_17_0" dir="l" state="m"/>
    <connection from=":i6_17" to="i6toi4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i6_9" to="i6too6" fromLane="0" toLane="1" via=":i6_18_0" dir="r" state="m"/>
    <connection from=":i6_18" to="i6too6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i6_10" to="i6toi7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i6_11" to="i6toc" fromLane="0" toLane="1" via=":i6_19_0" dir="l" state="m"/>
    <connection from=":i6_19" to="i6toc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i7_0" to="i7toi6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":i7_1" to="i7too7" fromLane="0" toLane="1" via=":i7_6_0" dir="l" state="m"/>
    <connection from=":i7_6" to="i7too7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i7_2" to="i7toi0" fromLane="0" toLane="1" via=":i7_7_0" dir="r" state="m"/>
    <connection from=":i7_7" to="i7toi0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i7_3" to="i7toi6" fromLane="0" toLane="1" via=":i7_8_0" dir="l" state="m"/>
    <connection from=":i7_8" to="i7toi6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":i7_4" to="i7too7" fromLane="0" toLane="1" via=":i7_9_0" dir="r" state="m"/>
    <connection from=":i7_9" to="i7too7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":i7_5" to="i7toi0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o0_0" to="o0too2" fromLane="0" toLane="1" via=":o0_6_0" dir="L" state="m"/>
    <connection from=":o0_6" to="o0too2" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":o0_1" to="o0toi0" fromLane="0" toLane="1" via=":o0_7_0" dir="l" state="m"/>
    <connection from=":o0_7" to="o0toi0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o0_2" to="o0too7" fromLane="0" toLane="1" via=":o0_8_0" dir="r" state="m"/>
    <connection from=":o0_8" to="o0too7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o0_3" to="o0too2" fromLane="0" toLane="1" via=":o0_9_0" dir="l" state="m"/>
    <connection from=":o0_9" to="o0too2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o0_4" to="o0toi0" fromLane="0" toLane="1" via=":o0_10_0" dir="r" state="m"/>
    <connection from=":o0_10" to="o0toi0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o0_5" to="o0too7" fromLane="0" toLane="1" via=":o0_11_0" dir="R" state="m"/>
    <connection from=":o0_11" to="o0too7" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":o2_0" to="o2too3" fromLane="0" toLane="1" via=":o2_6_0" dir="L" state="m"/>
    <connection from=":o2_6" to="o2too3" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":o2_1" to="o2toi2" fromLane="0" toLane="1" via=":o2_7_0" dir="l" state="m"/>
    <connection from=":o2_7" to="o2toi2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o2_2" to="o2too0" fromLane="0" toLane="1" via=":o2_8_0" dir="r" state="m"/>
    <connection from=":o2_8" to="o2too0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o2_3" to="o2too3" fromLane="0" toLane="1" via=":o2_9_0" dir="l" state="m"/>
    <connection from=":o2_9" to="o2too3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o2_4" to="o2toi2" fromLane="0" toLane="1" via=":o2_10_0" dir="r" state="m"/>
    <connection from=":o2_10" to="o2toi2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o2_5" to="o2too0" fromLane="0" toLane="1" via=":o2_11_0" dir="R" state="m"/>
    <connection from=":o2_11" to="o2too0" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":o3_0" to="o3too4" fromLane="0" toLane="1" via=":o3_6_0" dir="L" state="m"/>
    <connection from=":o3_6" to="o3too4" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":o3_1" to="o3toi3" fromLane="0" toLane="1" via=":o3_7_0" dir="l" state="m"/>
    <connection from=":o3_7" to="o3toi3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o3_2" to="o3too2" fromLane="0" toLane="1" via=":o3_8_0" dir="r" state="m"/>
    <connection from=":o3_8" to="o3too2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o3_3" to="o3too4" fromLane="0" toLane="1" via=":o3_9_0" dir="l" state="m"/>
    <connection from=":o3_9" to="o3too4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o3_4" to="o3toi3" fromLane="0" toLane="1" via=":o3_10_0" dir="r" state="m"/>
    <connection from=":o3_10" to="o3toi3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o3_5" to="o3too2" fromLane="0" toLane="1" via=":o3_11_0" dir="R" state="m"/>
    <connection from=":o3_11" to="o3too2" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":o4_0" to="o4too6" fromLane="0" toLane="1" via=":o4_6_0" dir="L" state="m"/>
    <connection from=":o4_6" to="o4too6" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":o4_1" to="o4toi4" fromLane="0" toLane="1" via=":o4_7_0" dir="l" state="m"/>
    <connection from=":o4_7" to="o4toi4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o4_2" to="o4too3" fromLane="0" toLane="1" via=":o4_8_0" dir="r" state="m"/>
    <connection from=":o4_8" to="o4too3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o4_3" to="o4too6" fromLane="0" toLane="1" via=":o4_9_0" dir="l" state="m"/>
    <connection from=":o4_9" to="o4too6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o4_4" to="o4toi4" fromLane="0" toLane="1" via=":o4_10_0" dir="r" state="m"/>
    <connection from=":o4_10" to="o4toi4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o4_5" to="o4too3" fromLane="0" toLane="1" via=":o4_11_0" dir="R" state="m"/>
    <connection from=":o4_11" to="o4too3" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":o6_0" to="o6too4" fromLane="0" toLane="1" via=":o6_6_0" dir="r" state="m"/>
    <connection from=":o6_6" to="o6too4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o6_1" to="o6too7" fromLane="0" toLane="1" via=":o6_7_0" dir="l" state="m"/>
    <connection from=":o6_7" to="o6too7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o6_2" to="o6toi6" fromLane="0" toLane="1" via=":o6_8_0" dir="r" state="m"/>
    <connection from=":o6_8" to="o6toi6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o6_3" to="o6too4" fromLane="0" toLane="1" via=":o6_9_0" dir="R" state="m"/>
    <connection from=":o6_9" to="o6too4" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":o6_4" to="o6too7" fromLane="0" toLane="1" via=":o6_10_0" dir="L" state="m"/>
    <connection from=":o6_10" to="o6too7" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":o6_5" to="o6toi6" fromLane="0" toLane="1" via=":o6_11_0" dir="l" state="m"/>
    <connection from=":o6_11" to="o6toi6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o7_0" to="o7toi7" fromLane="0" toLane="1" via=":o7_6_0" dir="r" state="m"/>
    <connection from=":o7_6" to="o7toi7" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o7_1" to="o7too6" fromLane="0" toLane="1" via=":o7_7_0" dir="R" state="m"/>
    <connection from=":o7_7" to="o7too6" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":o7_2" to="o7too0" fromLane="0" toLane="1" via=":o7_8_0" dir="L" state="m"/>
    <connection from=":o7_8" to="o7too0" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":o7_3" to="o7toi7" fromLane="0" toLane="1" via=":o7_9_0" dir="l" state="m"/>
    <connection from=":o7_9" to="o7toi7" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o7_4" to="o7too6" fromLane="0" toLane="1" via=":o7_10_0" dir="r" state="m"/>
    <connection from=":o7_10" to="o7too6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o7_5" to="o7too0" fromLane="0" toLane="1" via=":o7_11_0" dir="l" state="m"/>
    <connection from=":o7_11" to="o7too0" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":c_c0" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c1" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c2" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c3" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w0" to=":c_c3" fromLane="0" toLane="0" tl="c" linkIndex="15" dir="s" state="M"/>
    <connection from=":c_w0" to="ctoi4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i2toc" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w1" to=":c_c0" fromLane="0" toLane="0" tl="c" linkIndex="12" dir="s" state="M"/>
    <connection from=":c_w1" to="ctoi2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i0toc" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w2" to=":c_c1" fromLane="0" toLane="0" tl="c" linkIndex="13" dir="s" state="M"/>
    <connection from=":c_w2" to="ctoi0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i6toc" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w3" to=":c_c2" fromLane="0" toLane="0" tl="c" linkIndex="14" dir="s" state="M"/>
    <connection from=":c_w3" to="ctoi6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i4toc" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_c0" to=":i0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_c1" to=":i0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_c2" to=":i0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_c3" to=":i0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_w0" to=":i0_c3" fromLane="0" toLane="0" tl="i0" linkIndex="15" dir="s" state="M"/>
    <connection from=":i0_w0" to="i0toi2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o0toi0" to=":i0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_w1" to=":i0_c0" fromLane="0" toLane="0" tl="i0" linkIndex="12" dir="s" state="M"/>
    <connection from=":i0_w1" to="i0too0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i7toi0" to=":i0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_w2" to=":i0_c1" fromLane="0" toLane="0" tl="i0" linkIndex="13" dir="s" state="M"/>
    <connection from=":i0_w2" to="i0toi7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ctoi0" to=":i0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i0_w3" to=":i0_c2" fromLane="0" toLane="0" tl="i0" linkIndex="14" dir="s" state="M"/>
    <connection from=":i0_w3" to="i0toc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i2toi0" to=":i0_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_c0" to=":i2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_c1" to=":i2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_c2" to=":i2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_c3" to=":i2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_w0" to=":i2_c3" fromLane="0" toLane="0" tl="i2" linkIndex="15" dir="s" state="M"/>
    <connection from=":i2_w0" to="i2toi3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o2toi2" to=":i2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_w1" to=":i2_c0" fromLane="0" toLane="0" tl="i2" linkIndex="12" dir="s" state="M"/>
    <connection from=":i2_w1" to="i2too2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i0toi2" to=":i2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_w2" to=":i2_c1" fromLane="0" toLane="0" tl="i2" linkIndex="13" dir="s" state="M"/>
    <connection from=":i2_w2" to="i2toi0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ctoi2" to=":i2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i2_w3" to=":i2_c2" fromLane="0" toLane="0" tl="i2" linkIndex="14" dir="s" state="M"/>
    <connection from=":i2_w3" to="i2toc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i3toi2" to=":i2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i3_c0" to=":i3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i3_c1" to=":i3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i3_c2" to=":i3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i3_w0" to=":i3_c2" fromLane="0" toLane="0" tl="i3" linkIndex="8" dir="s" state="M"/>
    <connection from=":i3_w0" to="i3too3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i2toi3" to=":i3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i3_w1" to=":i3_c0" fromLane="0" toLane="0" tl="i3" linkIndex="6" dir="s" state="M"/>
    <connection from=":i3_w1" to="i3toi2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i4toi3" to=":i3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i3_w2" to=":i3_c1" fromLane="0" toLane="0" tl="i3" linkIndex="7" dir="s" state="M"/>
    <connection from=":i3_w2" to="i3toi4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o3toi3" to=":i3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_c0" to=":i4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_c1" to=":i4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_c2" to=":i4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_c3" to=":i4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_w0" to=":i4_c3" fromLane="0" toLane="0" tl="i4" linkIndex="15" dir="s" state="M"/>
    <connection from=":i4_w0" to="i4too4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i3toi4" to=":i4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_w1" to=":i4_c0" fromLane="0" toLane="0" tl="i4" linkIndex="12" dir="s" state="M"/>
    <connection from=":i4_w1" to="i4toi3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ctoi4" to=":i4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_w2" to=":i4_c1" fromLane="0" toLane="0" tl="i4" linkIndex="13" dir="s" state="M"/>
    <connection from=":i4_w2" to="i4toc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i6toi4" to=":i4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i4_w3" to=":i4_c2" fromLane="0" toLane="0" tl="i4" linkIndex="14" dir="s" state="M"/>
    <connection from=":i4_w3" to="i4toi6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o4toi4" to=":i4_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_c0" to=":i6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_c1" to=":i6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_c2" to=":i6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_c3" to=":i6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_w0" to=":i6_c3" fromLane="0" toLane="0" tl="i6" linkIndex="15" dir="s" state="M"/>
    <connection from=":i6_w0" to="i6toi4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ctoi6" to=":i6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_w1" to=":i6_c0" fromLane="0" toLane="0" tl="i6" linkIndex="12" dir="s" state="M"/>
    <connection from=":i6_w1" to="i6toc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i7toi6" to=":i6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_w2" to=":i6_c1" fromLane="0" toLane="0" tl="i6" linkIndex="13" dir="s" state="M"/>
    <connection from=":i6_w2" to="i6toi7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o6toi6" to=":i6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i6_w3" to=":i6_c2" fromLane="0" toLane="0" tl="i6" linkIndex="14" dir="s" state="M"/>
    <connection from=":i6_w3" to="i6too6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i4toi6" to=":i6_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i7_c0" to=":i7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i7_c1" to=":i7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i7_c2" to=":i7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i7_w0" to=":i7_c2" fromLane="0" toLane="0" tl="i7" linkIndex="8" dir="s" state="M"/>
    <connection from=":i7_w0" to="i7toi6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i0toi7" to=":i7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i7_w1" to=":i7_c0" fromLane="0" toLane="0" tl="i7" linkIndex="6" dir="s" state="M"/>
    <connection from=":i7_w1" to="i7toi0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o7toi7" to=":i7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":i7_w2" to=":i7_c1" fromLane="0" toLane="0" tl="i7" linkIndex="7" dir="s" state="M"/>
    <connection from=":i7_w2" to="i7too7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i6toi7" to=":i7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o0_c0" to=":o0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o0_c1" to=":o0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o0_c2" to=":o0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o0_w0" to=":o0_c2" fromLane="0" toLane="0" tl="o0" linkIndex="8" dir="s" state="M"/>
    <connection from=":o0_w0" to="o0too2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o7too0" to=":o0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o0_w1" to=":o0_c0" fromLane="0" toLane="0" tl="o0" linkIndex="6" dir="s" state="M"/>
    <connection from=":o0_w1" to="o0too7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i0too0" to=":o0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o0_w2" to=":o0_c1" fromLane="0" toLane="0" tl="o0" linkIndex="7" dir="s" state="M"/>
    <connection from=":o0_w2" to="o0toi0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o2too0" to=":o0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o2_c0" to=":o2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o2_c1" to=":o2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o2_c2" to=":o2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o2_w0" to=":o2_c2" fromLane="0" toLane="0" tl="o2" linkIndex="8" dir="s" state="M"/>
    <connection from=":o2_w0" to="o2too3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o0too2" to=":o2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o2_w1" to=":o2_c0" fromLane="0" toLane="0" tl="o2" linkIndex="6" dir="s" state="M"/>
    <connection from=":o2_w1" to="o2too0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i2too2" to=":o2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o2_w2" to=":o2_c1" fromLane="0" toLane="0" tl="o2" linkIndex="7" dir="s" state="M"/>
    <connection from=":o2_w2" to="o2toi2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o3too2" to=":o2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o3_c0" to=":o3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o3_c1" to=":o3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o3_c2" to=":o3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o3_w0" to=":o3_c2" fromLane="0" toLane="0" tl="o3" linkIndex="8" dir="s" state="M"/>
    <connection from=":o3_w0" to="o3too4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o2too3" to=":o3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o3_w1" to=":o3_c0" fromLane="0" toLane="0" tl="o3" linkIndex="6" dir="s" state="M"/>
    <connection from=":o3_w1" to="o3too2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i3too3" to=":o3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o3_w2" to=":o3_c1" fromLane="0" toLane="0" tl="o3" linkIndex="7" dir="s" state="M"/>
    <connection from=":o3_w2" to="o3toi3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o4too3" to=":o3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o4_c0" to=":o4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o4_c1" to=":o4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o4_c2" to=":o4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o4_w0" to=":o4_c2" fromLane="0" toLane="0" tl="o4" linkIndex="8" dir="s" state="M"/>
    <connection from=":o4_w0" to="o4too6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o3too4" to=":o4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o4_w1" to=":o4_c0" fromLane="0" toLane="0" tl="o4" linkIndex="6" dir="s" state="M"/>
    <connection from=":o4_w1" to="o4too3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i4too4" to=":o4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o4_w2" to=":o4_c1" fromLane="0" toLane="0" tl="o4" linkIndex="7" dir="s" state="M"/>
    <connection from=":o4_w2" to="o4toi4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o6too4" to=":o4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o6_c0" to=":o6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o6_c1" to=":o6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o6_c2" to=":o6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o6_w0" to=":o6_c2" fromLane="0" toLane="0" tl="o6" linkIndex="8" dir="s" state="M"/>
    <connection from=":o6_w0" to="o6too4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i6too6" to=":o6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o6_w1" to=":o6_c0" fromLane="0" toLane="0" tl="o6" linkIndex="6" dir="s" state="M"/>
    <connection from=":o6_w1" to="o6toi6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o7too6" to=":o6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o6_w2" to=":o6_c1" fromLane="0" toLane="0" tl="o6" linkIndex="7" dir="s" state="M"/>
    <connection from=":o6_w2" to="o6too7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o4too6" to=":o6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o7_c0" to=":o7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o7_c1" to=":o7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o7_c2" to=":o7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o7_w0" to=":o7_c2" fromLane="0" toLane="0" tl="o7" linkIndex="8" dir="s" state="M"/>
    <connection from=":o7_w0" to="o7toi7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o0too7" to=":o7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o7_w1" to=":o7_c0" fromLane="0" toLane="0" tl="o7" linkIndex="6" dir="s" state="M"/>
    <connection from=":o7_w1" to="o7too0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o6too7" to=":o7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o7_w2" to=":o7_c1" fromLane="0" toLane="0" tl="o7" linkIndex="7" dir="s" state="M"/>
    <connection from=":o7_w2" to="o7too6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="i7too7" to=":o7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
