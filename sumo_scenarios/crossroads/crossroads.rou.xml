<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger"/>
    <vType id="bus" vClass="bus"/>
    <vType id="bike" vClass="bicycle"/>
    <vType id="scooter" vClass="scooter" maxSpeed="5.5"/>
    <vType id="cart" vClass="delivery" maxSpeed="4.5" length="3.0" width="1.4"/>
    <vType id="ped" vClass="pedestrian"/>
    <flow id="bus_L1" type="bus" line="L1" begin="0" end="600" period="60.00" departLane="best">
        <route edges="W_C C_E"/>
        <stop busStop="bs_W" duration="12"/>
        <stop busStop="bs_E" duration="12"/>
    </flow>
    <flow id="bus_L2" type="bus" line="L2" begin="0" end="600" period="90.00" departLane="best">
        <route edges="W_C C_N"/>
        <stop busStop="bs_W" duration="12"/>
        <stop busStop="bs_N" duration="12"/>
    </flow>
    <flow id="car_0" type="car" from="N_C" to="C_S" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_1" type="car" from="N_C" to="C_E" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_2" type="car" from="N_C" to="C_W" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_3" type="car" from="S_C" to="C_N" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_4" type="car" from="S_C" to="C_E" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_5" type="car" from="S_C" to="C_W" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_6" type="car" from="E_C" to="C_N" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_7" type="car" from="E_C" to="C_S" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_8" type="car" from="E_C" to="C_W" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_9" type="car" from="W_C" to="C_N" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_10" type="car" from="W_C" to="C_S" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="car_11" type="car" from="W_C" to="C_E" begin="0" end="600" probability="0.0250" departLane="best" departSpeed="max"/>
    <flow id="bike_0" type="bike" from="N_C" to="C_S" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_1" type="bike" from="N_C" to="C_E" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_2" type="bike" from="N_C" to="C_W" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_3" type="bike" from="S_C" to="C_N" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_4" type="bike" from="S_C" to="C_E" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_5" type="bike" from="S_C" to="C_W" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_6" type="bike" from="E_C" to="C_N" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_7" type="bike" from="E_C" to="C_S" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_8" type="bike" from="E_C" to="C_W" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_9" type="bike" from="W_C" to="C_N" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_10" type="bike" from="W_C" to="C_S" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <flow id="bike_11" type="bike" from="W_C" to="C_E" begin="0" end="600" probability="0.0120" departLane="best" departSpeed="max"/>
    <personFlow id="walk_0" type="ped" begin="0" end="600" probability="0.0200"><walk from="N_C" to="C_S"/></personFlow>
    <personFlow id="walk_1" type="ped" begin="0" end="600" probability="0.0200"><walk from="N_C" to="C_E"/></personFlow>
    <personFlow id="walk_2" type="ped" begin="0" end="600" probability="0.0200"><walk from="N_C" to="C_W"/></personFlow>
    <personFlow id="walk_3" type="ped" begin="0" end="600" probability="0.0200"><walk from="S_C" to="C_N"/></personFlow>
    <personFlow id="walk_4" type="ped" begin="0" end="600" probability="0.0200"><walk from="S_C" to="C_E"/></personFlow>
    <personFlow id="walk_5" type="ped" begin="0" end="600" probability="0.0200"><walk from="S_C" to="C_W"/></personFlow>
    <personFlow id="walk_6" type="ped" begin="0" end="600" probability="0.0200"><walk from="E_C" to="C_N"/></personFlow>
    <personFlow id="walk_7" type="ped" begin="0" end="600" probability="0.0200"><walk from="E_C" to="C_S"/></personFlow>
    <personFlow id="walk_8" type="ped" begin="0" end="600" probability="0.0200"><walk from="E_C" to="C_W"/></personFlow>
    <personFlow id="walk_9" type="ped" begin="0" end="600" probability="0.0200"><walk from="W_C" to="C_N"/></personFlow>
    <personFlow id="walk_10" type="ped" begin="0" end="600" probability="0.0200"><walk from="W_C" to="C_S"/></personFlow>
    <personFlow id="walk_11" type="ped" begin="0" end="600" probability="0.0200"><walk from="W_C" to="C_E"/></personFlow>
    <personFlow id="ride_0" type="ped" begin="0" end="600" probability="0.0200"><walk from="S_C" busStop="bs_W"/><ride busStop="bs_E" lines="L1"/><walk to="E_C"/></personFlow>
    <personFlow id="ride_1" type="ped" begin="0" end="600" probability="0.0160"><walk from="N_C" busStop="bs_W"/><ride busStop="bs_N" lines="L2"/><walk to="N_C"/></personFlow>
    <personFlow id="ride_2" type="ped" begin="0" end="600" probability="0.0160"><walk from="W_C" busStop="bs_W"/><ride busStop="bs_E" lines="L1 L2"/><walk to="C_E"/></personFlow>
</routes>
