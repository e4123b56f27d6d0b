<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="A0_A1" from="A0" to="A1" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A1_A0" from="A1" to="A0" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A1_A2" from="A1" to="A2" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A2_A1" from="A2" to="A1" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A2_A3" from="A2" to="A3" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A3_A2" from="A3" to="A2" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A3_A4" from="A3" to="A4" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A4_A3" from="A4" to="A3" numLanes="4" speed="13.89" priority="2">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" allow="bus" width="3.20"/>
        <lane index="3" disallow="pedestrian bicycle" width="3.20"/>
    </edge>
    <edge id="A1n_A1" from="A1n" to="A1" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A1_A1n" from="A1" to="A1n" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A1s_A1" from="A1s" to="A1" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A1_A1s" from="A1" to="A1s" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A2n_A2" from="A2n" to="A2" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A2_A2n" from="A2" to="A2n" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A2s_A2" from="A2s" to="A2" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A2_A2s" from="A2" to="A2s" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A3n_A3" from="A3n" to="A3" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A3_A3n" from="A3" to="A3n" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A3s_A3" from="A3s" to="A3" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="A3_A3s" from="A3" to="A3s" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
</edges>
