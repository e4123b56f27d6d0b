<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="rN" x="0.00" y="22.00" type="priority"/>
    <node id="rW" x="-22.00" y="0.00" type="priority"/>
    <node id="rS" x="0.00" y="-22.00" type="priority"/>
    <node id="rE" x="22.00" y="0.00" type="priority"/>
    <node id="N" x="0.00" y="140.00" type="priority"/>
    <node id="W" x="-140.00" y="0.00" type="priority"/>
    <node id="S" x="0.00" y="-140.00" type="priority"/>
    <node id="E" x="140.00" y="0.00" type="priority"/>
</nodes>
