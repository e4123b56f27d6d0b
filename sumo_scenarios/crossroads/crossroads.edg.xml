<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="N_C" from="N" to="C" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="C_N" from="C" to="N" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="S_C" from="S" to="C" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="C_S" from="C" to="S" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="E_C" from="E" to="C" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="C_E" from="C" to="E" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="W_C" from="W" to="C" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="C_W" from="C" to="W" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
</edges>
