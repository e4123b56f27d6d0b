<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="RW_R1" from="RW" to="R1" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="R1_RW" from="R1" to="RW" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="R1_R2" from="R1" to="R2" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="R2_R1" from="R2" to="R1" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="R2_RE" from="R2" to="RE" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="RE_R2" from="RE" to="R2" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="R1_P1" from="R1" to="P1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P1_R1" from="P1" to="R1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="R2_P2" from="R2" to="P2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P2_R2" from="P2" to="R2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P1_P2" from="P1" to="P2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P2_P1" from="P2" to="P1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P1_Q1" from="P1" to="Q1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="Q1_P1" from="Q1" to="P1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P2_Q2" from="P2" to="Q2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="Q2_P2" from="Q2" to="P2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="Q1_Q2" from="Q1" to="Q2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="Q2_Q1" from="Q2" to="Q1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="PW_P1" from="PW" to="P1" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P1_PW" from="P1" to="PW" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="P2_PE" from="P2" to="PE" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
    <edge id="PE_P2" from="PE" to="P2" numLanes="1" speed="5.00" priority="1">
        <lane index="0" allow="pedestrian bicycle scooter delivery" width="4.00"/>
    </edge>
</edges>
