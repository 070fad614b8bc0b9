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
    <edge id="n03ton04" from="n03" to="n04" numLanes="1" speed="11.11"/>
    <edge id="n04ton03" from="n04" to="n03" numLanes="1" speed="11.11"/>
    <edge id="n04ton14" from="n04" to="n14" numLanes="1" speed="11.11"/>
    <edge id="n14ton04" from="n14" to="n04" numLanes="1" speed="11.11"/>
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
    <edge id="n14ton15" from="n14" to="n15" numLanes="1" speed="11.11"/>
    <edge id="n15ton14" from="n15" to="n14" numLanes="1" speed="11.11"/>
    <edge id="n15ton25" from="n15" to="n25" numLanes="1" speed="11.11"/>
    <edge id="n25ton15" from="n25" to="n15" numLanes="1" speed="11.11"/>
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
    <edge id="n24ton25" from="n24" to="n25" numLanes="1" speed="11.11"/>
    <edge id="n25ton24" from="n25" to="n24" numLanes="1" speed="11.11"/>
    <edge id="n25ton35" from="n25" to="n35" numLanes="1" speed="11.11"/>
    <edge id="n35ton25" from="n35" to="n25" numLanes="1" speed="11.11"/>
    <edge id="n30ton40" from="n30" to="n40" numLanes="1" speed="11.11"/>
    <edge id="n40ton30" from="n40" to="n30" numLanes="1" speed="11.11"/>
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
    <edge id="n34ton44" from="n34" to="n44" numLanes="1" speed="11.11"/>
    <edge id="n44ton34" from="n44" to="n34" numLanes="1" speed="11.11"/>
    <edge id="n34ton35" from="n34" to="n35" numLanes="1" speed="11.11"/>
    <edge id="n35ton34" from="n35" to="n34" numLanes="1" speed="11.11"/>
    <edge id="n35ton45" from="n35" to="n45" numLanes="1" speed="11.11"/>
    <edge id="n45ton35" from="n45" to="n35" numLanes="1" speed="11.11"/>
    <edge id="n40ton41" from="n40" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n41ton40" from="n41" to="n40" numLanes="1" speed="11.11"/>
    <edge id="n41ton51" from="n41" to="n51" numLanes="1" speed="11.11"/>
    <edge id="n51ton41" from="n51" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n41ton42" from="n41" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton41" from="n42" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n42ton52" from="n42" to="n52" numLanes="1" speed="11.11"/>
    <edge id="n52ton42" from="n52" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton43" from="n42" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n43ton42" from="n43" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n43ton53" from="n43" to="n53" numLanes="1" speed="11.11"/>
    <edge id="n53ton43" from="n53" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n43ton44" from="n43" to="n44" numLanes="1" speed="11.11"/>
    <edge id="n44ton43" from="n44" to="n43" numLanes="1" speed="11.11"/>
    <edge id="n44ton54" from="n44" to="n54" numLanes="1" speed="11.11"/>
    <edge id="n54ton44" from="n54" to="n44" numLanes="1" speed="11.11"/>
    <edge id="n44ton45" from="n44" to="n45" numLanes="1" speed="11.11"/>
    <edge id="n45ton44" from="n45" to="n44" numLanes="1" speed="11.11"/>
    <edge id="n51ton52" from="n51" to="n52" numLanes="1" speed="11.11"/>
    <edge id="n52ton51" from="n52" to="n51" numLanes="1" speed="11.11"/>
    <edge id="n52ton53" from="n52" to="n53" numLanes="1" speed="11.11"/>
    <edge id="n53ton52" from="n53" to="n52" numLanes="1" speed="11.11"/>
    <edge id="n53ton54" from="n53" to="n54" numLanes="1" speed="11.11"/>
    <edge id="n54ton53" from="n54" to="n53" numLanes="1" speed="11.11"/>
    <edge id="n10ton01" from="n10" to="n01" numLanes="1" speed="11.11" shape="100.00,0.00 15.00,0.00 12.07,0.29 9.26,1.14 6.67,2.53 4.39,4.39 2.53,6.67 1.14,9.26 0.29,12.07 0.00,15.00 0.00,100.00"/>
    <edge id="n01ton10" from="n01" to="n10" numLanes="1" speed="11.11" shape="0.00,100.00 0.00,15.00 0.29,12.07 1.14,9.26 2.53,6.67 4.39,4.39 6.67,2.53 9.26,1.14 12.07,0.29 15.00,0.00 100.00,0.00"/>
    <edge id="n15ton04" from="n15" to="n04" numLanes="1" speed="11.11" shape="100.00,500.00 15.00,500.00 12.07,499.71 9.26,498.86 6.67,497.47 4.39,495.61 2.53,493.33 1.14,490.74 0.29,487.93 0.00,485.00 0.00,400.00"/>
    <edge id="n04ton15" from="n04" to="n15" numLanes="1" speed="11.11" shape="0.00,400.00 0.00,485.00 0.29,487.93 1.14,490.74 2.53,493.33 4.39,495.61 6.67,497.47 9.26,498.86 12.07,499.71 15.00,500.00 100.00,500.00"/>
    <edge id="n40ton51" from="n40" to="n51" numLanes="1" speed="11.11" shape="400.00,0.00 485.00,0.00 487.93,0.29 490.74,1.14 493.33,2.53 495.61,4.39 497.47,6.67 498.86,9.26 499.71,12.07 500.00,15.00 500.00,100.00"/>
    <edge id="n51ton40" from="n51" to="n40" numLanes="1" speed="11.11" shape="500.00,100.00 500.00,15.00 499.71,12.07 498.86,9.26 497.47,6.67 495.61,4.39 493.33,2.53 490.74,1.14 487.93,0.29 485.00,0.00 400.00,0.00"/>
    <edge id="n45ton54" from="n45" to="n54" numLanes="1" speed="11.11" shape="400.00,500.00 485.00,500.00 487.93,499.71 490.74,498.86 493.33,497.47 495.61,495.61 497.47,493.33 498.86,490.74 499.71,487.93 500.00,485.00 500.00,400.00"/>
    <edge id="n54ton45" from="n54" to="n45" numLanes="1" speed="11.11" shape="500.00,400.00 500.00,485.00 499.71,487.93 498.86,490.74 497.47,493.33 495.61,495.61 493.33,497.47 490.74,498.86 487.93,499.71 485.00,500.00 400.00,500.00"/>
</edges>
