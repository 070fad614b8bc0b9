<?xml version="1.0" encoding="UTF-8"?>
<!-- town01 junctions [m]; the four corners of the lattice are curved roads (radius 15 m), not junctions -->
<nodes>
    <node id="n01" x="0.0" y="100.0"/>
    <node id="n02" x="0.0" y="200.0"/>
    <node id="n03" x="0.0" y="300.0"/>
    <node id="n04" x="0.0" y="400.0"/>
    <node id="n10" x="100.0" y="0.0"/>
    <node id="n11" x="100.0" y="100.0"/>
    <node id="n12" x="100.0" y="200.0"/>
    <node id="n13" x="100.0" y="300.0"/>
    <node id="n14" x="100.0" y="400.0"/>
    <node id="n15" x="100.0" y="500.0"/>
    <node id="n20" x="200.0" y="0.0"/>
    <node id="n21" x="200.0" y="100.0"/>
    <node id="n22" x="200.0" y="200.0"/>
    <node id="n23" x="200.0" y="300.0"/>
    <node id="n24" x="200.0" y="400.0"/>
    <node id="n25" x="200.0" y="500.0"/>
    <node id="n30" x="300.0" y="0.0"/>
    <node id="n31" x="300.0" y="100.0"/>
    <node id="n32" x="300.0" y="200.0"/>
    <node id="n33" x="300.0" y="300.0"/>
    <node id="n34" x="300.0" y="400.0"/>
    <node id="n35" x="300.0" y="500.0"/>
    <node id="n40" x="400.0" y="0.0"/>
    <node id="n41" x="400.0" y="100.0"/>
    <node id="n42" x="400.0" y="200.0"/>
    <node id="n43" x="400.0" y="300.0"/>
    <node id="n44" x="400.0" y="400.0"/>
    <node id="n45" x="400.0" y="500.0"/>
    <node id="n51" x="500.0" y="100.0"/>
    <node id="n52" x="500.0" y="200.0"/>
    <node id="n53" x="500.0" y="300.0"/>
    <node id="n54" x="500.0" y="400.0"/>
</nodes>
