<?xml version="1.0" encoding="UTF-8"?>
<!-- town01 roads: one lane per direction, 40 km/h -->
<edges>
    <edge id="n01ton11" from="n01" to="n11" numLanes="1" speed="11.11"/>
    <edge id="n11ton01" from="n11" to="n01" numLanes="1" speed="11.11"/>
    <edge id="n01ton02" from="n01" to="n02" numLanes="1" speed="11.11"/>
    <edge id="n02ton01" from="n02" to="n01" numLanes="1" speed="11.11"/>
    <edge id="n02ton12" from="n02" to="n12" numLanes="1" speed="11.11"/>
    <edge id="n12ton02" from="n12" to="n02" numLanes="1" speed="11.11"/>
    <edge id="n02ton03" from="n02" to="n03" numLanes="1" speed="11.11"/>
    <edge id="n03ton02" from="n03" to="n02" numLanes="1" speed="11.11"/>
    <edge id="n03ton13" from="n03" to="n13" numLanes="1" speed="11.11"/>
    <edge id="n13ton03" from="n13" to="n03" numLanes="1" speed="11.11"/>
    <edge id="n10ton20" from="n10" to="n20" numLanes="1" speed="11.11"/>
    <edge id="n20ton10" from="n20" to="n10" numLanes="1" speed="11.11"/>
    <edge id="n10ton11" from="n10" to="n11" numLanes="1" speed="11.11"/>
    <edge id="n11ton10" from="n11" to="n10" numLanes="1" speed="11.11"/>
    <edge id="n11ton21" from="n11" to="n21" numLanes="1" speed="11.11"/>
    <edge id="n21ton11" from="n21" to="n11" numLanes="1" speed="11.11"/>
    <edge id="n11ton12" from="n11" to="n12" numLanes="1" speed="11.11"/>
    <edge id="n12ton11" from="n12" to="n11" numLanes="1" speed="11.11"/>
    <edge id="n12ton22" from="n12" to="n22" numLanes="1" speed="11.11"/>
    <edge id="n22ton12" from="n22" to="n12" numLanes="1" speed="11.11"/>
    <edge id="n12ton13" from="n12" to="n13" numLanes="1" speed="11.11"/>
    <edge id="n13ton12" from="n13" to="n12" numLanes="1" speed="11.11"/>
    <edge id="n13ton23" from="n13" to="n23" numLanes="1" speed="11.11"/>
    <edge id="n23ton13" from="n23" to="n13" numLanes="1" speed="11.11"/>
    <edge id="n13ton14" from="n13" to="n14" numLanes="1" speed="11.11"/>
    <edge id="n14ton13" from="n14" to="n13" numLanes="1" speed="11.11"/>
    <edge id="n14ton24" from="n14" to="n24" numLanes="1" speed="11.11"/>
    <edge id="n24ton14" from="n24" to="n14" numLanes="1" speed="11.11"/>
    <edge id="n20ton30" from="n20" to="n30" numLanes="1" speed="11.11"/>
    <edge id="n30ton20" from="n30" to="n20" numLanes="1" speed="11.11"/>
    <edge id="n20ton21" from="n20" to="n21" numLanes="1" speed="11.11"/>
    <edge id="n21ton20" from="n21" to="n20" numLanes="1" speed="11.11"/>
    <edge id="n21ton31" from="n21" to="n31" numLanes="1" speed="11.11"/>
    <edge id="n31ton21" from="n31" to="n21" numLanes="1" speed="11.11"/>
    <edge id="n21ton22" from="n21" to="n22" numLanes="1" speed="11.11"/>
    <edge id="n22ton21" from="n22" to="n21" numLanes="1" speed="11.11"/>
    <edge id="n22ton32" from="n22" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n32ton22" from="n32" to="n22" numLanes="1" speed="11.11"/>
    <edge id="n22ton23" from="n22" to="n23" numLanes="1" speed="11.11"/>
    <edge id="n23ton22" from="n23" to="n22" numLanes="1" speed="11.11"/>
    <edge id="n23ton33" from="n23" to="n33" numLanes="1" speed="11.11"/>
    <edge id="n33ton23" from="n33" to="n23" numLanes="1" speed="11.11"/>
    <edge id="n23ton24" from="n23" to="n24" numLanes="1" speed="11.11"/>
    <edge id="n24ton23" from="n24" to="n23" numLanes="1" speed="11.11"/>
    <edge id="n24ton34" from="n24" to="n34" numLanes="1" speed="11.11"/>
    <edge id="n34ton24" from="n34" to="n24" numLanes="1" speed="11.11"/>
    <edge id="n30ton31" from="n30" to="n31" numLanes="1" speed="11.11"/>
    <edge id="n31ton30" from="n31" to="n30" numLanes="1" speed="11.11"/>
    <edge id="n31ton41" from="n31" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n41ton31" from="n41" to="n31" numLanes="1" speed="11.11"/>
    <edge id="n31ton32" from="n31" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n32ton31" from="n32" to="n31" numLanes="1" speed="11.11"/>
    <edge id="n32ton42" from="n32" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton32" from="n42" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n32ton33" from="n32" to="n33" numLanes="1" speed="11.11"/>
    <edge id="n33ton32" from="n33" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n33ton43" from="n33" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n43ton33" from="n43" to="n33" numLanes="1" speed="11.11"/>
    <edge id="n33ton34" from="n33" to="n34" numLanes="1" speed="11.11"/>
    <edge id="n34ton33" from="n34" to="n33" numLanes="1" speed="11.11"/>
    <edge id="n41ton42" from="n41" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton41" from="n42" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n42ton43" from="n42" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n43ton42" from="n43" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n10ton01" from="n10" to="n01" numLanes="1" speed="11.11" shape="100.00,0.00 15.00,0.00 12.07,0.29 9.26,1.14 6.67,2.53 4.39,4.39 2.53,6.67 1.14,9.26 0.29,12.07 0.00,15.00 0.00,100.00"/>
    <edge id="n01ton10" from="n01" to="n10" numLanes="1" speed="11.11" shape="0.00,100.00 0.00,15.00 0.29,12.07 1.14,9.26 2.53,6.67 4.39,4.39 6.67,2.53 9.26,1.14 12.07,0.29 15.00,0.00 100.00,0.00"/>
    <edge id="n14ton03" from="n14" to="n03" numLanes="1" speed="11.11" shape="100.00,400.00 15.00,400.00 12.07,399.71 9.26,398.86 6.67,397.47 4.39,395.61 2.53,393.33 1.14,390.74 0.29,387.93 0.00,385.00 0.00,300.00"/>
    <edge id="n03ton14" from="n03" to="n14" numLanes="1" speed="11.11" shape="0.00,300.00 0.00,385.00 0.29,387.93 1.14,390.74 2.53,393.33 4.39,395.61 6.67,397.47 9.26,398.86 12.07,399.71 15.00,400.00 100.00,400.00"/>
    <edge id="n30ton41" from="n30" to="n41" numLanes="1" speed="11.11" shape="300.00,0.00 385.00,0.00 387.93,0.29 390.74,1.14 393.33,2.53 395.61,4.39 397.47,6.67 398.86,9.26 399.71,12.07 400.00,15.00 400.00,100.00"/>
    <edge id="n41ton30" from="n41" to="n30" numLanes="1" speed="11.11" shape="400.00,100.00 400.00,15.00 399.71,12.07 398.86,9.26 397.47,6.67 395.61,4.39 393.33,2.53 390.74,1.14 387.93,0.29 385.00,0.00 300.00,0.00"/>
    <edge id="n34ton43" from="n34" to="n43" numLanes="1" speed="11.11" shape="300.00,400.00 385.00,400.00 387.93,399.71 390.74,398.86 393.33,397.47 395.61,395.61 397.47,393.33 398.86,390.74 399.71,387.93 400.00,385.00 400.00,300.00"/>
    <edge id="n43ton34" from="n43" to="n34" numLanes="1" speed="11.11" shape="400.00,300.00 400.00,385.00 399.71,387.93 398.86,390.74 397.47,393.33 395.61,395.61 393.33,397.47 390.74,398.86 387.93,399.71 385.00,400.00 300.00,400.00"/>
</edges>
