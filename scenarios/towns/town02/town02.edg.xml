<?xml version="1.0" encoding="UTF-8"?>
<!-- town02 roads: one lane per direction, 40 km/h -->
<edges>
    <edge id="n01ton11" from="n01" to="n11" numLanes="1" speed="11.11"/>
    <edge id="n11ton01" from="n11" to="n01" numLanes="1" speed="11.11"/>
    <edge id="n01ton02" from="n01" to="n02" numLanes="1" speed="11.11"/>
    <edge id="n02ton01" from="n02" to="n01" numLanes="1" speed="11.11"/>
    <edge id="n02ton12" from="n02" to="n12" numLanes="1" speed="11.11"/>
    <edge id="n12ton02" from="n12" to="n02" numLanes="1" speed="11.11"/>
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
    <edge id="n13ton23" from="n13" to="n23" numLanes="1" speed="11.11"/>
    <edge id="n23ton13" from="n23" to="n13" numLanes="1" speed="11.11"/>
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
    <edge id="n31ton41" from="n31" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n41ton31" from="n41" to="n31" numLanes="1" speed="11.11"/>
    <edge id="n31ton32" from="n31" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n32ton31" from="n32" to="n31" numLanes="1" speed="11.11"/>
    <edge id="n32ton42" from="n32" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton32" from="n42" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n32ton33" from="n32" to="n33" numLanes="1" speed="11.11"/>
    <edge id="n33ton32" from="n33" to="n32" numLanes="1" speed="11.11"/>
    <edge id="n41ton42" from="n41" to="n42" numLanes="1" speed="11.11"/>
    <edge id="n42ton41" from="n42" to="n41" numLanes="1" speed="11.11"/>
    <edge id="n10ton01" from="n10" to="n01" numLanes="1" speed="11.11" shape="90.00,0.00 15.00,0.00 12.07,0.29 9.26,1.14 6.67,2.53 4.39,4.39 2.53,6.67 1.14,9.26 0.29,12.07 0.00,15.00 0.00,80.00"/>
    <edge id="n01ton10" from="n01" to="n10" numLanes="1" speed="11.11" shape="0.00,80.00 0.00,15.00 0.29,12.07 1.14,9.26 2.53,6.67 4.39,4.39 6.67,2.53 9.26,1.14 12.07,0.29 15.00,0.00 90.00,0.00"/>
    <edge id="n13ton02" from="n13" to="n02" numLanes="1" speed="11.11" shape="90.00,260.00 15.00,260.00 12.07,259.71 9.26,258.86 6.67,257.47 4.39,255.61 2.53,253.33 1.14,250.74 0.29,247.93 0.00,245.00 0.00,190.00"/>
    <edge id="n02ton13" from="n02" to="n13" numLanes="1" speed="11.11" shape="0.00,190.00 0.00,245.00 0.29,247.93 1.14,250.74 2.53,253.33 4.39,255.61 6.67,257.47 9.26,258.86 12.07,259.71 15.00,260.00 90.00,260.00"/>
    <edge id="n30ton41" from="n30" to="n41" numLanes="1" speed="11.11" shape="280.00,0.00 335.00,0.00 337.93,0.29 340.74,1.14 343.33,2.53 345.61,4.39 347.47,6.67 348.86,9.26 349.71,12.07 350.00,15.00 350.00,80.00"/>
    <edge id="n41ton30" from="n41" to="n30" numLanes="1" speed="11.11" shape="350.00,80.00 350.00,15.00 349.71,12.07 348.86,9.26 347.47,6.67 345.61,4.39 343.33,2.53 340.74,1.14 337.93,0.29 335.00,0.00 280.00,0.00"/>
    <edge id="n33ton42" from="n33" to="n42" numLanes="1" speed="11.11" shape="280.00,260.00 335.00,260.00 337.93,259.71 340.74,258.86 343.33,257.47 345.61,255.61 347.47,253.33 348.86,250.74 349.71,247.93 350.00,245.00 350.00,190.00"/>
    <edge id="n42ton33" from="n42" to="n33" numLanes="1" speed="11.11" shape="350.00,190.00 350.00,245.00 349.71,247.93 348.86,250.74 347.47,253.33 345.61,255.61 343.33,257.47 340.74,258.86 337.93,259.71 335.00,260.00 280.00,260.00"/>
</edges>
