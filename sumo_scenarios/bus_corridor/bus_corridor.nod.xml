<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="A0" x="-300.00" y="0.00" type="priority"/>
    <node id="A1" x="-120.00" y="0.00" type="priority"/>
    <node id="A2" x="60.00" y="0.00" type="traffic_light"/>
    <node id="A3" x="240.00" y="0.00" type="priority"/>
    <node id="A4" x="420.00" y="0.00" type="priority"/>
    <node id="A1n" x="-120.00" y="120.00" type="priority"/>
    <node id="A1s" x="-120.00" y="-120.00" type="priority"/>
    <node id="A2n" x="60.00" y="120.00" type="priority"/>
    <node id="A2s" x="60.00" y="-120.00" type="priority"/>
    <node id="A3n" x="240.00" y="120.00" type="priority"/>
    <node id="A3s" x="240.00" y="-120.00" type="priority"/>
</nodes>
