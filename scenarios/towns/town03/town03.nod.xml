<?xml version="1.0" encoding="UTF-8"?>
<!-- town03 junctions [m]: written by urbandrive/sim/ring_town.py (urbandrive towns build town03) -->
<nodes>
    <node id="c" x="250.00" y="250.00"/>
    <node id="o0" x="480.00" y="250.00"/>
    <node id="o2" x="250.00" y="480.00"/>
    <node id="o3" x="87.37" y="412.63"/>
    <node id="o4" x="20.00" y="250.00"/>
    <node id="o6" x="250.00" y="20.00"/>
    <node id="o7" x="412.63" y="87.37"/>
    <node id="i0" x="350.00" y="250.00"/>
    <node id="i2" x="250.00" y="350.00"/>
    <node id="i3" x="179.29" y="320.71"/>
    <node id="i4" x="150.00" y="250.00"/>
    <node id="i6" x="250.00" y="150.00"/>
    <node id="i7" x="320.71" y="179.29"/>
</nodes>
