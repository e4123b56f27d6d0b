<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="rN_rW" from="rN" to="rW" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="N_rN" from="N" to="rN" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rN_N" from="rN" to="N" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="W_rW" from="W" to="rW" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rW_W" from="rW" to="W" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="S_rS" from="S" to="rS" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rS_S" from="rS" to="S" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="E_rE" from="E" to="rE" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <edge id="rE_E" from="rE" to="E" numLanes="3" speed="13.89" priority="1">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" allow="bicycle" width="1.50"/>
        <lane index="2" disallow="pedestrian" width="3.20"/>
    </edge>
    <roundabout nodes="rN rW rS rE" edges="rN_rW rW_rS rS_rE rE_rN"/>
</edges>
