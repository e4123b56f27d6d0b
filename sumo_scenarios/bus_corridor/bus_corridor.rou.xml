<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger"/>
    <vType id="bus" vClass="bus"/>
    <vType id="bike" vClass="bicycle"/>
    <vType id="scooter" vClass="scooter" maxSpeed="5.5"/>
    <vType id="cart" vClass="delivery" maxSpeed="4.5" length="3.0" width="1.4"/>
    <vType id="ped" vClass="pedestrian"/>
    <flow id="bus_B1" type="bus" line="B1" begin="0" end="600" period="45.00" departLane="best">
        <route edges="A0_A1 A1_A2 A2_A3 A3_A4"/>
        <stop busStop="bs_1" duration="12"/>
        <stop busStop="bs_2" duration="12"/>
        <stop busStop="bs_3" duration="12"/>
        <stop busStop="bs_4" duration="12"/>
    </flow>
    <flow id="bus_B2" type="bus" line="B2" begin="0" end="600" period="60.00" departLane="best">
        <route edges="A4_A3 A3_A2 A2_A1 A1_A0"/>
        <stop busStop="bs_4r" duration="12"/>
        <stop busStop="bs_2r" duration="12"/>
    </flow>
    <flow id="car_0" type="car" from="A0_A1" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_1" type="car" from="A0_A1" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_2" type="car" from="A0_A1" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_3" type="car" from="A0_A1" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_4" type="car" from="A0_A1" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_5" type="car" from="A0_A1" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_6" type="car" from="A0_A1" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_7" type="car" from="A4_A3" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_8" type="car" from="A4_A3" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_9" type="car" from="A4_A3" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_10" type="car" from="A4_A3" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_11" type="car" from="A4_A3" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_12" type="car" from="A4_A3" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_13" type="car" from="A4_A3" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_14" type="car" from="A1n_A1" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_15" type="car" from="A1n_A1" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_16" type="car" from="A1n_A1" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_17" type="car" from="A1n_A1" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_18" type="car" from="A1n_A1" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_19" type="car" from="A1n_A1" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_20" type="car" from="A1n_A1" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_21" type="car" from="A1s_A1" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_22" type="car" from="A1s_A1" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_23" type="car" from="A1s_A1" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_24" type="car" from="A1s_A1" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_25" type="car" from="A1s_A1" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_26" type="car" from="A1s_A1" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_27" type="car" from="A1s_A1" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_28" type="car" from="A2n_A2" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_29" type="car" from="A2n_A2" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_30" type="car" from="A2n_A2" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_31" type="car" from="A2n_A2" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_32" type="car" from="A2n_A2" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_33" type="car" from="A2n_A2" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_34" type="car" from="A2n_A2" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_35" type="car" from="A2s_A2" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_36" type="car" from="A2s_A2" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_37" type="car" from="A2s_A2" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_38" type="car" from="A2s_A2" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_39" type="car" from="A2s_A2" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_40" type="car" from="A2s_A2" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_41" type="car" from="A2s_A2" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_42" type="car" from="A3n_A3" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_43" type="car" from="A3n_A3" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_44" type="car" from="A3n_A3" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_45" type="car" from="A3n_A3" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_46" type="car" from="A3n_A3" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_47" type="car" from="A3n_A3" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_48" type="car" from="A3n_A3" to="A3_A3s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_49" type="car" from="A3s_A3" to="A1_A0" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_50" type="car" from="A3s_A3" to="A3_A4" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_51" type="car" from="A3s_A3" to="A1_A1n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_52" type="car" from="A3s_A3" to="A1_A1s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_53" type="car" from="A3s_A3" to="A2_A2n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_54" type="car" from="A3s_A3" to="A2_A2s" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="car_55" type="car" from="A3s_A3" to="A3_A3n" begin="0" end="600" probability="0.0060" departLane="best" departSpeed="max"/>
    <flow id="bike_0" type="bike" from="A0_A1" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_1" type="bike" from="A0_A1" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_2" type="bike" from="A0_A1" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_3" type="bike" from="A0_A1" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_4" type="bike" from="A0_A1" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_5" type="bike" from="A0_A1" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_6" type="bike" from="A0_A1" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_7" type="bike" from="A4_A3" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_8" type="bike" from="A4_A3" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_9" type="bike" from="A4_A3" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_10" type="bike" from="A4_A3" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_11" type="bike" from="A4_A3" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_12" type="bike" from="A4_A3" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_13" type="bike" from="A4_A3" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_14" type="bike" from="A1n_A1" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_15" type="bike" from="A1n_A1" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_16" type="bike" from="A1n_A1" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_17" type="bike" from="A1n_A1" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_18" type="bike" from="A1n_A1" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_19" type="bike" from="A1n_A1" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_20" type="bike" from="A1n_A1" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_21" type="bike" from="A1s_A1" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_22" type="bike" from="A1s_A1" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_23" type="bike" from="A1s_A1" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_24" type="bike" from="A1s_A1" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_25" type="bike" from="A1s_A1" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_26" type="bike" from="A1s_A1" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_27" type="bike" from="A1s_A1" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_28" type="bike" from="A2n_A2" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_29" type="bike" from="A2n_A2" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_30" type="bike" from="A2n_A2" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_31" type="bike" from="A2n_A2" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_32" type="bike" from="A2n_A2" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_33" type="bike" from="A2n_A2" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_34" type="bike" from="A2n_A2" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_35" type="bike" from="A2s_A2" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_36" type="bike" from="A2s_A2" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_37" type="bike" from="A2s_A2" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_38" type="bike" from="A2s_A2" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_39" type="bike" from="A2s_A2" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_40" type="bike" from="A2s_A2" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_41" type="bike" from="A2s_A2" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_42" type="bike" from="A3n_A3" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_43" type="bike" from="A3n_A3" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_44" type="bike" from="A3n_A3" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_45" type="bike" from="A3n_A3" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_46" type="bike" from="A3n_A3" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_47" type="bike" from="A3n_A3" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_48" type="bike" from="A3n_A3" to="A3_A3s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_49" type="bike" from="A3s_A3" to="A1_A0" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_50" type="bike" from="A3s_A3" to="A3_A4" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_51" type="bike" from="A3s_A3" to="A1_A1n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_52" type="bike" from="A3s_A3" to="A1_A1s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_53" type="bike" from="A3s_A3" to="A2_A2n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_54" type="bike" from="A3s_A3" to="A2_A2s" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <flow id="bike_55" type="bike" from="A3s_A3" to="A3_A3n" begin="0" end="600" probability="0.0030" departLane="best" departSpeed="max"/>
    <personFlow id="walk_0" type="ped" begin="0" end="600" probability="0.0040"><walk from="A0_A1" to="A3_A4"/></personFlow>
    <personFlow id="walk_1" type="ped" begin="0" end="600" probability="0.0040"><walk from="A0_A1" to="A1_A1s"/></personFlow>
    <personFlow id="walk_2" type="ped" begin="0" end="600" probability="0.0040"><walk from="A0_A1" to="A2_A2s"/></personFlow>
    <personFlow id="walk_3" type="ped" begin="0" end="600" probability="0.0040"><walk from="A0_A1" to="A3_A3s"/></personFlow>
    <personFlow id="walk_4" type="ped" begin="0" end="600" probability="0.0040"><walk from="A4_A3" to="A1_A1n"/></personFlow>
    <personFlow id="walk_5" type="ped" begin="0" end="600" probability="0.0040"><walk from="A4_A3" to="A2_A2n"/></personFlow>
    <personFlow id="walk_6" type="ped" begin="0" end="600" probability="0.0040"><walk from="A4_A3" to="A3_A3n"/></personFlow>
    <personFlow id="walk_7" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1n_A1" to="A1_A0"/></personFlow>
    <personFlow id="walk_8" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1n_A1" to="A1_A1s"/></personFlow>
    <personFlow id="walk_9" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1n_A1" to="A2_A2s"/></personFlow>
    <personFlow id="walk_10" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1n_A1" to="A3_A3s"/></personFlow>
    <personFlow id="walk_11" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1s_A1" to="A3_A4"/></personFlow>
    <personFlow id="walk_12" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1s_A1" to="A2_A2n"/></personFlow>
    <personFlow id="walk_13" type="ped" begin="0" end="600" probability="0.0040"><walk from="A1s_A1" to="A3_A3n"/></personFlow>
    <personFlow id="walk_14" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2n_A2" to="A1_A0"/></personFlow>
    <personFlow id="walk_15" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2n_A2" to="A1_A1n"/></personFlow>
    <personFlow id="walk_16" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2n_A2" to="A2_A2s"/></personFlow>
    <personFlow id="walk_17" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2n_A2" to="A3_A3s"/></personFlow>
    <personFlow id="walk_18" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2s_A2" to="A3_A4"/></personFlow>
    <personFlow id="walk_19" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2s_A2" to="A1_A1s"/></personFlow>
    <personFlow id="walk_20" type="ped" begin="0" end="600" probability="0.0040"><walk from="A2s_A2" to="A3_A3n"/></personFlow>
    <personFlow id="walk_21" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3n_A3" to="A1_A0"/></personFlow>
    <personFlow id="walk_22" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3n_A3" to="A1_A1n"/></personFlow>
    <personFlow id="walk_23" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3n_A3" to="A2_A2n"/></personFlow>
    <personFlow id="walk_24" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3n_A3" to="A3_A3s"/></personFlow>
    <personFlow id="walk_25" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3s_A3" to="A3_A4"/></personFlow>
    <personFlow id="walk_26" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3s_A3" to="A1_A1s"/></personFlow>
    <personFlow id="walk_27" type="ped" begin="0" end="600" probability="0.0040"><walk from="A3s_A3" to="A2_A2s"/></personFlow>
    <personFlow id="ride_0" type="ped" begin="0" end="600" probability="0.0240"><walk from="A1n_A1" busStop="bs_2"/><ride busStop="bs_4" lines="B1"/><walk to="A3_A3s"/></personFlow>
    <personFlow id="ride_1" type="ped" begin="0" end="600" probability="0.0160"><walk from="A3s_A3" busStop="bs_3"/><ride busStop="bs_4" lines="B1"/><walk to="A3_A4"/></personFlow>
    <personFlow id="ride_2" type="ped" begin="0" end="600" probability="0.0120"><walk from="A2s_A2" busStop="bs_4r"/><ride busStop="bs_2r" lines="B2"/><walk to="A1_A1n"/></personFlow>
</routes>
