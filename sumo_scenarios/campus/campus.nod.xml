<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="RW" x="-200.00" y="0.00" type="priority"/>
    <node id="R1" x="-60.00" y="0.00" type="priority"/>
    <node id="R2" x="60.00" y="0.00" type="priority"/>
    <node id="RE" x="200.00" y="0.00" type="priority"/>
    <node id="P1" x="-60.00" y="90.00" type="priority"/>
    <node id="P2" x="60.00" y="90.00" type="priority"/>
    <node id="Q1" x="-60.00" y="180.00" type="priority"/>
    <node id="Q2" x="60.00" y="180.00" type="priority"/>
    <node id="PW" x="-160.00" y="90.00" type="priority"/>
    <node id="PE" x="160.00" y="90.00" type="priority"/>
</nodes>
