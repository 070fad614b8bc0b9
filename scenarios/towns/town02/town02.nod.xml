<?xml version="1.0" encoding="UTF-8"?>
<!-- town02 junctions [m]; the four corners of the lattice are curved roads (radius 15 m), not junctions -->
<nodes>
    <node id="n01" x="0.0" y="80.0"/>
    <node id="n02" x="0.0" y="190.0"/>
    <node id="n03" x="0.0" y="260.0"/>
    <node id="n10" x="90.0" y="0.0"/>
    <node id="n11" x="90.0" y="80.0"/>
    <node id="n12" x="90.0" y="190.0"/>
    <node id="n13" x="90.0" y="260.0"/>
    <node id="n14" x="90.0" y="340.0"/>
    <node id="n20" x="170.0" y="0.0"/>
    <node id="n21" x="170.0" y="80.0"/>
    <node id="n22" x="170.0" y="190.0"/>
    <node id="n23" x="170.0" y="260.0"/>
    <node id="n24" x="170.0" y="340.0"/>
    <node id="n30" x="280.0" y="0.0"/>
    <node id="n31" x="280.0" y="80.0"/>
    <node id="n32" x="280.0" y="190.0"/>
    <node id="n33" x="280.0" y="260.0"/>
    <node id="n34" x="280.0" y="340.0"/>
    <node id="n40" x="350.0" y="0.0"/>
    <node id="n41" x="350.0" y="80.0"/>
    <node id="n42" x="350.0" y="190.0"/>
    <node id="n43" x="350.0" y="260.0"/>
    <node id="n44" x="350.0" y="340.0"/>
    <node id="n51" x="440.0" y="80.0"/>
    <node id="n52" x="440.0" y="190.0"/>
    <node id="n53" x="440.0" y="260.0"/>
</nodes>
