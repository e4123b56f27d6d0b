<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger"/>
    <vType id="bus" vClass="bus"/>
    <vType id="bike" vClass="bicycle"/>
    <vType id="scooter" vClass="scooter" maxSpeed="5.5"/>
    <vType id="cart" vClass="delivery" maxSpeed="4.5" length="3.0" width="1.4"/>
    <vType id="ped" vClass="pedestrian"/>
    <flow id="bus_C1" type="bus" line="C1" begin="0" end="600" period="80.00" departLane="best">
        <route edges="RW_R1 R1_R2 R2_RE"/>
        <stop busStop="bs_R" duration="12"/>
        <stop busStop="bs_RE" duration="12"/>
    </flow>
    <flow id="car_0" type="car" from="RW_R1" to="R2_RE" begin="0" end="600" probability="0.0400" departLane="best" departSpeed="max"/>
    <flow id="car_1" type="car" from="RE_R2" to="R1_RW" begin="0" end="600" probability="0.0400" departLane="best" departSpeed="max"/>
    <flow id="bike_0" type="bike" from="PW_P1" to="P2_PE" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_1" type="bike" from="PW_P1" to="Q1_Q2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_2" type="bike" from="PW_P1" to="Q2_Q1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_3" type="bike" from="PW_P1" to="P1_R1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_4" type="bike" from="PW_P1" to="P2_R2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_5" type="bike" from="PE_P2" to="P1_PW" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_6" type="bike" from="PE_P2" to="Q1_Q2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_7" type="bike" from="PE_P2" to="Q2_Q1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_8" type="bike" from="PE_P2" to="P1_R1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_9" type="bike" from="PE_P2" to="P2_R2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_10" type="bike" from="Q1_P1" to="P1_PW" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_11" type="bike" from="Q1_P1" to="P2_PE" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_12" type="bike" from="Q1_P1" to="Q1_Q2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_13" type="bike" from="Q1_P1" to="P1_R1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_14" type="bike" from="Q1_P1" to="P2_R2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_15" type="bike" from="Q2_P2" to="P1_PW" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_16" type="bike" from="Q2_P2" to="P2_PE" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_17" type="bike" from="Q2_P2" to="Q2_Q1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_18" type="bike" from="Q2_P2" to="P1_R1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_19" type="bike" from="Q2_P2" to="P2_R2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_20" type="bike" from="R1_P1" to="P1_PW" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_21" type="bike" from="R1_P1" to="P2_PE" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_22" type="bike" from="R1_P1" to="Q1_Q2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_23" type="bike" from="R1_P1" to="Q2_Q1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_24" type="bike" from="R1_P1" to="P2_R2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_25" type="bike" from="R2_P2" to="P1_PW" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_26" type="bike" from="R2_P2" to="P2_PE" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_27" type="bike" from="R2_P2" to="Q1_Q2" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_28" type="bike" from="R2_P2" to="Q2_Q1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_29" type="bike" from="R2_P2" to="P1_R1" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="scooter_0" type="scooter" from="PW_P1" to="P2_PE" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_1" type="scooter" from="PW_P1" to="Q2_Q1" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_2" type="scooter" from="PW_P1" to="P2_R2" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_3" type="scooter" from="PE_P2" to="Q1_Q2" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_4" type="scooter" from="PE_P2" to="P1_R1" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_5" type="scooter" from="Q1_P1" to="P1_PW" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_6" type="scooter" from="Q1_P1" to="Q1_Q2" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_7" type="scooter" from="Q1_P1" to="P2_R2" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_8" type="scooter" from="Q2_P2" to="P2_PE" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_9" type="scooter" from="Q2_P2" to="P1_R1" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_10" type="scooter" from="R1_P1" to="P1_PW" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_11" type="scooter" from="R1_P1" to="Q1_Q2" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_12" type="scooter" from="R1_P1" to="P2_R2" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_13" type="scooter" from="R2_P2" to="P2_PE" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="scooter_14" type="scooter" from="R2_P2" to="Q2_Q1" begin="0" end="600" probability="0.0040" departLane="best" departSpeed="max"/>
    <flow id="cart_0" type="cart" from="PW_P1" to="P2_PE" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_1" type="cart" from="PW_P1" to="P1_R1" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_2" type="cart" from="PE_P2" to="Q1_Q2" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_3" type="cart" from="PE_P2" to="P2_R2" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_4" type="cart" from="Q1_P1" to="Q1_Q2" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_5" type="cart" from="Q2_P2" to="P1_PW" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_6" type="cart" from="Q2_P2" to="P1_R1" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_7" type="cart" from="R1_P1" to="P2_PE" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_8" type="cart" from="R1_P1" to="P2_R2" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <flow id="cart_9" type="cart" from="R2_P2" to="Q1_Q2" begin="0" end="600" probability="0.0020" departLane="best" departSpeed="max"/>
    <personFlow id="walk_0" type="ped" begin="0" end="600" probability="0.0100"><walk from="PW_P1" to="P2_PE"/></personFlow>
    <personFlow id="walk_1" type="ped" begin="0" end="600" probability="0.0100"><walk from="PW_P1" to="Q1_Q2"/></personFlow>
    <personFlow id="walk_2" type="ped" begin="0" end="600" probability="0.0100"><walk from="PW_P1" to="Q2_Q1"/></personFlow>
    <personFlow id="walk_3" type="ped" begin="0" end="600" probability="0.0100"><walk from="PW_P1" to="P1_R1"/></personFlow>
    <personFlow id="walk_4" type="ped" begin="0" end="600" probability="0.0100"><walk from="PW_P1" to="P2_R2"/></personFlow>
    <personFlow id="walk_5" type="ped" begin="0" end="600" probability="0.0100"><walk from="PE_P2" to="P1_PW"/></personFlow>
    <personFlow id="walk_6" type="ped" begin="0" end="600" probability="0.0100"><walk from="PE_P2" to="Q1_Q2"/></personFlow>
    <personFlow id="walk_7" type="ped" begin="0" end="600" probability="0.0100"><walk from="PE_P2" to="Q2_Q1"/></personFlow>
    <personFlow id="walk_8" type="ped" begin="0" end="600" probability="0.0100"><walk from="PE_P2" to="P1_R1"/></personFlow>
    <personFlow id="walk_9" type="ped" begin="0" end="600" probability="0.0100"><walk from="PE_P2" to="P2_R2"/></personFlow>
    <personFlow id="walk_10" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q1_P1" to="P1_PW"/></personFlow>
    <personFlow id="walk_11" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q1_P1" to="P2_PE"/></personFlow>
    <personFlow id="walk_12" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q1_P1" to="Q1_Q2"/></personFlow>
    <personFlow id="walk_13" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q1_P1" to="P1_R1"/></personFlow>
    <personFlow id="walk_14" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q1_P1" to="P2_R2"/></personFlow>
    <personFlow id="walk_15" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q2_P2" to="P1_PW"/></personFlow>
    <personFlow id="walk_16" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q2_P2" to="P2_PE"/></personFlow>
    <personFlow id="walk_17" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q2_P2" to="Q2_Q1"/></personFlow>
    <personFlow id="walk_18" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q2_P2" to="P1_R1"/></personFlow>
    <personFlow id="walk_19" type="ped" begin="0" end="600" probability="0.0100"><walk from="Q2_P2" to="P2_R2"/></personFlow>
    <personFlow id="walk_20" type="ped" begin="0" end="600" probability="0.0100"><walk from="R1_P1" to="P1_PW"/></personFlow>
    <personFlow id="walk_21" type="ped" begin="0" end="600" probability="0.0100"><walk from="R1_P1" to="P2_PE"/></personFlow>
    <personFlow id="walk_22" type="ped" begin="0" end="600" probability="0.0100"><walk from="R1_P1" to="Q1_Q2"/></personFlow>
    <personFlow id="walk_23" type="ped" begin="0" end="600" probability="0.0100"><walk from="R1_P1" to="Q2_Q1"/></personFlow>
    <personFlow id="walk_24" type="ped" begin="0" end="600" probability="0.0100"><walk from="R1_P1" to="P2_R2"/></personFlow>
    <personFlow id="walk_25" type="ped" begin="0" end="600" probability="0.0100"><walk from="R2_P2" to="P1_PW"/></personFlow>
    <personFlow id="walk_26" type="ped" begin="0" end="600" probability="0.0100"><walk from="R2_P2" to="P2_PE"/></personFlow>
    <personFlow id="walk_27" type="ped" begin="0" end="600" probability="0.0100"><walk from="R2_P2" to="Q1_Q2"/></personFlow>
    <personFlow id="walk_28" type="ped" begin="0" end="600" probability="0.0100"><walk from="R2_P2" to="Q2_Q1"/></personFlow>
    <personFlow id="walk_29" type="ped" begin="0" end="600" probability="0.0100"><walk from="R2_P2" to="P1_R1"/></personFlow>
    <personFlow id="ride_0" type="ped" begin="0" end="600" probability="0.0240"><walk from="Q1_P1" busStop="bs_R"/><ride busStop="bs_RE" lines="C1"/><walk to="R2_RE"/></personFlow>
    <personFlow id="ride_1" type="ped" begin="0" end="600" probability="0.0160"><walk from="PW_P1" busStop="bs_R"/><ride busStop="bs_RE" lines="C1"/><walk to="RE_R2"/></personFlow>
</routes>
