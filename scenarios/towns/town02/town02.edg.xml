<?xml version="1.0" encoding="UTF-8"?>
<!-- town02 roads: one lane per direction, 40 km/h -->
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
    <edge id="n12ton13" from="n12" to="n13" numLanes="1" speed="11.11"/>
    <edge id="n13ton12" from="n13" to="n12" numLanes="1" speed="11.11"/>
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
    <edge id="n30ton40" from="n30" to="n40" numLanes="1" speed="11.11"/>
    <edge id="n40ton30" from="n40" to="n30" numLanes="1" speed="11.11"/>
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
    <edge id="n34ton44" from="n34" to="n44" numLanes="1" speed="11.11"/>
    <edge id="n44ton34" from="n44" to="n34" numLanes="1" speed="11.11"/>
    <edge id="n40ton41" from="n40" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n41ton40" from="n41" to="n40" numLanes="1" speed="11.11"/>
    <edge id="n41ton51" from="n41" to="n51" numLanes="1" speed="11.11"/>
    <edge id="n51ton41" from="n51" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n41ton42" from="n41" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton41" from="n42" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n42ton52" from="n42" to="n52" numLanes="1" speed="11.11"/>
    <edge id="n52ton42" from="n52" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n43ton53" from="n43" to="n53" numLanes="1" speed="11.11"/>
    <edge id="n53ton43" from="n53" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n43ton44" from="n43" to="n44" numLanes="1" speed="11.11"/>
    <edge id="n44ton43" from="n44" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n51ton52" from="n51" to="n52" numLanes="1" speed="11.11"/>
    <edge id="n52ton51" from="n52" to="n51" numLanes="1" speed="11.11"/>
    <edge id="n52ton53" from="n52" to="n53" numLanes="1" speed="11.11"/>
    <edge id="n53ton52" from="n53" to="n52" numLanes="1" speed="11.11"/>
    <edge id="n10ton01" from="n10" to="n01" numLanes="1" speed="11.11" shape="90.00,0.00 15.00,0.00 12.07,0.29 9.26,1.14 6.67,2.53 4.39,4.39 2.53,6.67 1.14,9.26 0.29,12.07 0.00,15.00 0.00,80.00"/>
    <edge id="n01ton10" from="n01" to="n10" numLanes="1" speed="11.11" shape="0.00,80.00 0.00,15.00 0.29,12.07 1.14,9.26 2.53,6.67 4.39,4.39 6.67,2.53 9.26,1.14 12.07,0.29 15.00,0.00 90.00,0.00"/>
    <edge id="n14ton03" from="n14" to="n03" numLanes="1" speed="11.11" shape="90.00,340.00 15.00,340.00 12.07,339.71 9.26,338.86 6.67,337.47 4.39,335.61 2.53,333.33 1.14,330.74 0.29,327.93 0.00,325.00 0.00,260.00"/>
    <edge id="n03ton14" from="n03" to="n14" numLanes="1" speed="11.11" shape="0.00,260.00 0.00,325.00 0.29,327.93 1.14,330.74 2.53,333.33 4.39,335.61 6.67,337.47 9.26,338.86 12.07,339.71 15.00,340.00 90.00,340.00"/>
    <edge id="n40ton51" from="n40" to="n51" numLanes="1" speed="11.11" shape="350.00,0.00 425.00,0.00 427.93,0.29 430.74,1.14 433.33,2.53 435.61,4.39 437.47,6.67 438.86,9.26 439.71,12.07 440.00,15.00 440.00,80.00"/>
    <edge id="n51ton40" from="n51" to="n40" numLanes="1" speed="11.11" shape="440.00,80.00 440.00,15.00 439.71,12.07 438.86,9.26 437.47,6.67 435.61,4.39 433.33,2.53 430.74,1.14 427.93,0.29 425.00,0.00 350.00,0.00"/>
    <edge id="n44ton53" from="n44" to="n53" numLanes="1" speed="11.11" shape="350.00,340.00 425.00,340.00 427.93,339.71 430.74,338.86 433.33,337.47 435.61,335.61 437.47,333.33 438.86,330.74 439.71,327.93 440.00,325.00 440.00,260.00"/>
    <edge id="n53ton44" from="n53" to="n44" numLanes="1" speed="11.11" shape="440.00,260.00 440.00,325.00 439.71,327.93 438.86,330.74 437.47,333.33 435.61,335.61 433.33,337.47 430.74,338.86 427.93,339.71 425.00,340.00 350.00,340.00"/>
    <edge id="n12ton22" from="n12" to="n22" numLanes="1" speed="11.11"/>
    <edge id="n22ton12" from="n22" to="n12" numLanes="1" speed="11.11"/>
</edges>
