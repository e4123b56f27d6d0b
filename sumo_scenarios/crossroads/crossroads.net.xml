<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-150.00,-150.00,150.00,150.00" origBoundary="-150.00,-150.00,150.00,150.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="-3.95,8.20 -4.20,6.45"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="-3.95,8.20 -3.95,-8.20"/>
    </edge>
    <edge id=":C_2" function="internal">
        <lane id=":C_2_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="-3.95,8.20 -2.86,3.89 -0.02,-0.02"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian" speed="7.01" length="5.63" width="3.20" shape="-1.60,8.20 -2.01,5.31 -3.25,3.25 -3.51,3.09"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.40" width="3.20" shape="-1.60,8.20 -1.60,-8.20"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" disallow="pedestrian" speed="8.20" length="4.39" width="3.20" shape="-1.60,8.20 -0.72,4.72 -0.25,4.07"/>
    </edge>
    <edge id=":C_24" function="internal">
        <lane id=":C_24_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="-4.20,6.45 -4.22,6.34 -5.01,5.01 -6.34,4.22 -8.20,3.95"/>
    </edge>
    <edge id=":C_25" function="internal">
        <lane id=":C_25_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="-0.02,-0.02 3.89,-2.86 8.20,-3.95"/>
    </edge>
    <edge id=":C_26" function="internal">
        <lane id=":C_26_0" index="0" disallow="pedestrian" speed="7.01" length="5.01" width="3.20" shape="-3.51,3.09 -5.31,2.01 -8.20,1.60"/>
    </edge>
    <edge id=":C_27" function="internal">
        <lane id=":C_27_0" index="0" disallow="pedestrian" speed="8.20" length="10.58" width="3.20" shape="-0.25,4.07 1.57,1.57 4.72,-0.72 8.20,-1.60"/>
    </edge>
    <edge id=":C_6" function="internal">
        <lane id=":C_6_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="8.20,3.95 6.45,4.20"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="8.20,3.95 -8.20,3.95"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="8.20,3.95 3.89,2.86 -0.02,0.02"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian" speed="7.01" length="5.63" width="3.20" shape="8.20,1.60 5.31,2.01 3.25,3.25 3.09,3.51"/>
    </edge>
    <edge id=":C_10" function="internal">
        <lane id=":C_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.40" width="3.20" shape="8.20,1.60 -8.20,1.60"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian" speed="8.20" length="4.39" width="3.20" shape="8.20,1.60 4.72,0.72 4.07,0.25"/>
    </edge>
    <edge id=":C_28" function="internal">
        <lane id=":C_28_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="6.45,4.20 6.34,4.22 5.01,5.01 4.22,6.34 3.95,8.20"/>
    </edge>
    <edge id=":C_29" function="internal">
        <lane id=":C_29_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="-0.02,0.02 -2.86,-3.89 -3.95,-8.20"/>
    </edge>
    <edge id=":C_30" function="internal">
        <lane id=":C_30_0" index="0" disallow="pedestrian" speed="7.01" length="5.01" width="3.20" shape="3.09,3.51 2.01,5.31 1.60,8.20"/>
    </edge>
    <edge id=":C_31" function="internal">
        <lane id=":C_31_0" index="0" disallow="pedestrian" speed="8.20" length="10.58" width="3.20" shape="4.07,0.25 1.57,-1.57 -0.72,-4.72 -1.60,-8.20"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="3.95,-8.20 4.20,-6.45"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="3.95,-8.20 3.95,8.20"/>
    </edge>
    <edge id=":C_14" function="internal">
        <lane id=":C_14_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="3.95,-8.20 2.86,-3.89 0.02,0.02"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="pedestrian" speed="7.01" length="5.63" width="3.20" shape="1.60,-8.20 2.01,-5.31 3.25,-3.25 3.51,-3.09"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="pedestrian" speed="13.89" length="16.40" width="3.20" shape="1.60,-8.20 1.60,8.20"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="pedestrian" speed="8.20" length="4.39" width="3.20" shape="1.60,-8.20 0.72,-4.72 0.25,-4.07"/>
    </edge>
    <edge id=":C_32" function="internal">
        <lane id=":C_32_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="4.20,-6.45 4.22,-6.34 5.01,-5.01 6.34,-4.22 8.20,-3.95"/>
    </edge>
    <edge id=":C_33" function="internal">
        <lane id=":C_33_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="0.02,0.02 -3.89,2.86 -8.20,3.95"/>
    </edge>
    <edge id=":C_34" function="internal">
        <lane id=":C_34_0" index="0" disallow="pedestrian" speed="7.01" length="5.01" width="3.20" shape="3.51,-3.09 5.31,-2.01 8.20,-1.60"/>
    </edge>
    <edge id=":C_35" function="internal">
        <lane id=":C_35_0" index="0" disallow="pedestrian" speed="8.20" length="10.58" width="3.20" shape="0.25,-4.07 -1.57,-1.57 -4.72,0.72 -8.20,1.60"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="-8.20,-3.95 -6.45,-4.20"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="-8.20,-3.95 8.20,-3.95"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="-8.20,-3.95 -3.89,-2.86 0.02,-0.02"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" disallow="pedestrian" speed="7.01" length="5.63" width="3.20" shape="-8.20,-1.60 -5.31,-2.01 -3.25,-3.25 -3.09,-3.51"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" disallow="pedestrian" speed="13.89" length="16.40" width="3.20" shape="-8.20,-1.60 8.20,-1.60"/>
    </edge>
    <edge id=":C_23" function="internal">
        <lane id=":C_23_0" index="0" disallow="pedestrian" speed="8.20" length="4.39" width="3.20" shape="-8.20,-1.60 -4.72,-0.72 -4.07,-0.25"/>
    </edge>
    <edge id=":C_36" function="internal">
        <lane id=":C_36_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="-6.45,-4.20 -6.34,-4.22 -5.01,-5.01 -4.22,-6.34 -3.95,-8.20"/>
    </edge>
    <edge id=":C_37" function="internal">
        <lane id=":C_37_0" index="0" allow="bicycle" speed="8.95" length="9.28" width="1.50" shape="0.02,-0.02 2.86,3.89 3.95,8.20"/>
    </edge>
    <edge id=":C_38" function="internal">
        <lane id=":C_38_0" index="0" disallow="pedestrian" speed="7.01" length="5.01" width="3.20" shape="-3.09,-3.51 -2.01,-5.31 -1.60,-8.20"/>
    </edge>
    <edge id=":C_39" function="internal">
        <lane id=":C_39_0" index="0" disallow="pedestrian" speed="8.20" length="10.58" width="3.20" shape="-4.07,-0.25 -1.57,1.57 0.72,4.72 1.60,8.20"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="C_N N_C">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="4.70,6.20 -4.70,6.20" outlineShape="4.70,8.20 -4.70,8.20 -4.80,7.13 -5.09,6.26 -5.57,5.58 -6.26,5.09 -6.92,4.87 -4.70,4.20 4.70,4.20 6.92,4.87 6.26,5.09 5.58,5.57 5.09,6.26 4.80,7.13"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="C_E E_C">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="6.20,-4.70 6.20,4.70" outlineShape="8.20,-4.70 8.20,4.70 7.13,4.80 6.26,5.09 5.58,5.57 5.09,6.26 4.87,6.92 4.20,4.70 4.20,-4.70 4.87,-6.92 5.09,-6.26 5.57,-5.58 6.26,-5.09 7.13,-4.80"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="C_S S_C">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-4.70,-6.20 4.70,-6.20" outlineShape="-4.70,-8.20 4.70,-8.20 4.80,-7.13 5.09,-6.26 5.57,-5.58 6.26,-5.09 6.92,-4.87 4.70,-4.20 -4.70,-4.20 -6.92,-4.87 -6.26,-5.09 -5.58,-5.57 -5.09,-6.26 -4.80,-7.13"/>
    </edge>
    <edge id=":C_c3" function="crossing" crossingEdges="C_W W_C">
        <lane id=":C_c3_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-6.20,4.70 -6.20,-4.70" outlineShape="-8.20,4.70 -8.20,-4.70 -7.13,-4.80 -6.26,-5.09 -5.58,-5.57 -5.09,-6.26 -4.87,-6.92 -4.20,-4.70 -4.20,4.70 -4.87,6.92 -5.09,6.26 -5.57,5.58 -6.26,5.09 -7.13,4.80"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="-8.20,4.70 -8.20,6.70 -6.70,8.20 -4.70,8.20 -4.80,7.13 -5.09,6.26 -5.57,5.58 -6.26,5.09 -7.13,4.80"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="4.70,8.20 6.70,8.20 8.20,6.70 8.20,4.70 7.13,4.80 6.26,5.09 5.58,5.57 5.09,6.26 4.80,7.13"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="8.20,-4.70 8.20,-6.70 6.70,-8.20 4.70,-8.20 4.80,-7.13 5.09,-6.26 5.57,-5.58 6.26,-5.09 7.13,-4.80"/>
    </edge>
    <edge id=":C_w3" function="walkingarea">
        <lane id=":C_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="-4.70,-8.20 -6.70,-8.20 -8.20,-6.70 -8.20,-4.70 -7.13,-4.80 -6.26,-5.09 -5.58,-5.57 -5.09,-6.26 -4.80,-7.13"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="150.00,4.70 150.00,6.70 150.00,-6.70 150.00,-4.70"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-4.70,150.00 -6.70,150.00 6.70,150.00 4.70,150.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="4.70,-150.00 6.70,-150.00 -6.70,-150.00 -4.70,-150.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-150.00,-4.70 -150.00,-6.70 -150.00,6.70 -150.00,4.70"/>
    </edge>

    <edge id="C_E" from="C" to="E" priority="1">
        <lane id="C_E_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="8.20,-5.70 150.00,-5.70"/>
        <lane id="C_E_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="8.20,-3.95 150.00,-3.95"/>
        <lane id="C_E_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="8.20,-1.60 150.00,-1.60"/>
    </edge>
    <edge id="C_N" from="C" to="N" priority="1">
        <lane id="C_N_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="5.70,8.20 5.70,150.00"/>
        <lane id="C_N_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="3.95,8.20 3.95,150.00"/>
        <lane id="C_N_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="1.60,8.20 1.60,150.00"/>
    </edge>
    <edge id="C_S" from="C" to="S" priority="1">
        <lane id="C_S_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="-5.70,-8.20 -5.70,-150.00"/>
        <lane id="C_S_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="-3.95,-8.20 -3.95,-150.00"/>
        <lane id="C_S_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="-1.60,-8.20 -1.60,-150.00"/>
    </edge>
    <edge id="C_W" from="C" to="W" priority="1">
        <lane id="C_W_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="-8.20,5.70 -150.00,5.70"/>
        <lane id="C_W_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="-8.20,3.95 -150.00,3.95"/>
        <lane id="C_W_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="-8.20,1.60 -150.00,1.60"/>
    </edge>
    <edge id="E_C" from="E" to="C" priority="1">
        <lane id="E_C_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="150.00,5.70 8.20,5.70"/>
        <lane id="E_C_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="150.00,3.95 8.20,3.95"/>
        <lane id="E_C_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="150.00,1.60 8.20,1.60"/>
    </edge>
    <edge id="N_C" from="N" to="C" priority="1">
        <lane id="N_C_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="-5.70,150.00 -5.70,8.20"/>
        <lane id="N_C_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="-3.95,150.00 -3.95,8.20"/>
        <lane id="N_C_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="-1.60,150.00 -1.60,8.20"/>
    </edge>
    <edge id="S_C" from="S" to="C" priority="1">
        <lane id="S_C_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="5.70,-150.00 5.70,-8.20"/>
        <lane id="S_C_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="3.95,-150.00 3.95,-8.20"/>
        <lane id="S_C_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="1.60,-150.00 1.60,-8.20"/>
    </edge>
    <edge id="W_C" from="W" to="C" priority="1">
        <lane id="W_C_0" index="0" allow="pedestrian" speed="13.89" length="141.80" width="2.00" shape="-150.00,-5.70 -8.20,-5.70"/>
        <lane id="W_C_1" index="1" allow="bicycle" speed="13.89" length="141.80" width="1.50" shape="-150.00,-3.95 -8.20,-3.95"/>
        <lane id="W_C_2" index="2" disallow="pedestrian" speed="13.89" length="141.80" width="3.20" shape="-150.00,-1.60 -8.20,-1.60"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="37" state="gGggGgrrrrrrgGggGgrrrrrrrGrG"/>
        <phase duration="5"  state="gGggGgrrrrrrgGggGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrryyyyyyrrrrrrrrrr"/>
        <phase duration="37" state="rrrrrrgGggGgrrrrrrgGggGgGrGr"/>
        <phase duration="5"  state="rrrrrrgGggGgrrrrrrgGggGgrrrr"/>
        <phase duration="3"  state="rrrrrryyyyyyrrrrrryyyyyyrrrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="0.00" y="0.00" incLanes="N_C_0 N_C_1 N_C_2 E_C_0 E_C_1 E_C_2 S_C_0 S_C_1 S_C_2 W_C_0 W_C_1 W_C_2 :C_w1_0 :C_w2_0 :C_w3_0 :C_w0_0" intLanes=":C_24_0 :C_1_0 :C_25_0 :C_26_0 :C_4_0 :C_27_0 :C_28_0 :C_7_0 :C_29_0 :C_30_0 :C_10_0 :C_31_0 :C_32_0 :C_13_0 :C_33_0 :C_34_0 :C_16_0 :C_35_0 :C_36_0 :C_19_0 :C_37_0 :C_38_0 :C_22_0 :C_39_0 :C_c0_0 :C_c1_0 :C_c2_0 :C_c3_0" shape="-6.70,8.20 6.70,8.20 6.87,7.37 7.08,7.08 7.37,6.87 7.74,6.74 8.20,6.70 8.20,-6.70 7.37,-6.87 7.08,-7.08 6.87,-7.37 6.74,-7.74 6.70,-8.20 -6.70,-8.20 -6.87,-7.37 -7.08,-7.08 -7.37,-6.87 -7.74,-6.74 -8.20,-6.70 -8.20,6.70 -7.37,6.87 -7.08,7.08 -6.87,7.37 -6.74,7.74">
        <request index="0"  response="1001000000000000000000000000" foes="1001000000000100000010000000" cont="1"/>
        <request index="1"  response="0101101101000000000100000000" foes="0101111111100100010110001000" cont="0"/>
        <request index="2"  response="0011100100111111100100010000" foes="0011110110111111110110011000" cont="1"/>
        <request index="3"  response="1001000000000000000000000110" foes="1001000000100100010010000110" cont="1"/>
        <request index="4"  response="0101101100000000100100000000" foes="0101111110100100110110000100" cont="0"/>
        <request index="5"  response="0011100100011010100100000000" foes="0011110100011010110110000000" cont="1"/>
        <request index="6"  response="0011000000000010000000000000" foes="0011000100000010000000000000" cont="1"/>
        <request index="7"  response="1010000000010110000000111111" foes="1010100100010110001000111111" cont="0"/>
        <request index="8"  response="0110111111110110010000110110" foes="0110111111110110011000110110" cont="1"/>
        <request index="9"  response="0011000000010010000110000000" foes="0011100100010010000110000000" cont="1"/>
        <request index="10" response="1010000000110110000000111110" foes="1010100100110110000100111110" cont="0"/>
        <request index="11" response="0110011010110110000000110100" foes="0110011010110110000000110100" cont="1"/>
        <request index="12" response="0110000000000000000000000000" foes="0110000010000000000000000100" cont="1"/>
        <request index="13" response="0101000100000000101101000000" foes="0101010110001000111111100100" cont="0"/>
        <request index="14" response="1100100100010000100100011011" foes="1100110110011000110110111111" cont="1"/>
        <request index="15" response="0110000000000110000000000000" foes="0110010010000110000000100100" cont="1"/>
        <request index="16" response="0101100100000000101100000000" foes="0101110110000100111110100100" cont="0"/>
        <request index="17" response="1100100100000000100100011010" foes="1100110110000000110100011010" cont="1"/>
        <request index="18" response="1100000000000000000000000010" foes="1100000000000000000100000010" cont="1"/>
        <request index="19" response="1010000000111111000000010110" foes="1010001000111111100100010110" cont="0"/>
        <request index="20" response="1001010000110110011011110110" foes="1001011000110110111111110110" cont="1"/>
        <request index="21" response="1100000110000000000000010010" foes="1100000110000000100100010010" cont="1"/>
        <request index="22" response="1010000000111110000000110110" foes="1010000100111110100100110110" cont="0"/>
        <request index="23" response="1001000000110100011010110110" foes="1001000000110100011010110110" cont="1"/>
        <request index="24" response="0000000000000000000000000000" foes="0000100100010010001001111111" cont="0"/>
        <request index="25" response="0000000000000000000000000000" foes="0000010010001001111111100100" cont="0"/>
        <request index="26" response="0000000000000000000000000000" foes="0000001001111111100100010010" cont="0"/>
        <request index="27" response="0000000000000000000000000000" foes="0000111111100100010010001001" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="150.00" y="0.00" incLanes="C_E_0 C_E_1 C_E_2" intLanes="" shape="150.00,0.00 150.00,-6.70 150.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="150.00" incLanes="C_N_0 C_N_1 C_N_2" intLanes="" shape="0.00,150.00 6.70,150.00 0.00,150.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-150.00" incLanes="C_S_0 C_S_1 C_S_2" intLanes="" shape="0.00,-150.00 -6.70,-150.00 0.00,-150.00"/>
    <junction id="W" type="dead_end" x="-150.00" y="0.00" incLanes="C_W_0 C_W_1 C_W_2" intLanes="" shape="-150.00,0.00 -150.00,6.70 -150.00,0.00"/>

    <junction id=":C_24_0" type="internal" x="-4.20" y="6.45" incLanes=":C_0_0" intLanes=":C_7_0 :C_10_0 :C_14_0 :C_17_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_25_0" type="internal" x="-0.02" y="-0.02" incLanes=":C_2_0 :C_14_0 S_C_1 S_C_2" intLanes=":C_33_0 :C_4_0 :C_7_0 :C_8_0 :C_10_0 :C_11_0 :C_12_0 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_19_0 :C_20_0 :C_22_0 :C_23_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_26_0" type="internal" x="-3.51" y="3.09" incLanes=":C_3_0 N_C_1" intLanes=":C_1_0 :C_2_0 :C_7_0 :C_10_0 :C_14_0 :C_17_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_27_0" type="internal" x="-0.25" y="4.07" incLanes=":C_5_0 :C_14_0 S_C_1 S_C_2" intLanes=":C_33_0 :C_7_0 :C_8_0 :C_10_0 :C_11_0 :C_12_0 :C_13_0 :C_14_0 :C_15_0 :C_16_0 :C_19_0 :C_20_0 :C_22_0 :C_23_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_28_0" type="internal" x="6.45" y="4.20" incLanes=":C_6_0" intLanes=":C_13_0 :C_16_0 :C_20_0 :C_23_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_29_0" type="internal" x="-0.02" y="0.02" incLanes=":C_8_0 W_C_1 W_C_2" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_10_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_18_0 :C_19_0 :C_20_0 :C_21_0 :C_22_0 :C_c1_0 :C_c2_0"/>
    <junction id=":C_30_0" type="internal" x="3.09" y="3.51" incLanes=":C_9_0 E_C_1" intLanes=":C_7_0 :C_8_0 :C_13_0 :C_16_0 :C_20_0 :C_23_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_31_0" type="internal" x="4.07" y="0.25" incLanes=":C_11_0 W_C_1 W_C_2" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_18_0 :C_19_0 :C_20_0 :C_21_0 :C_22_0 :C_c1_0 :C_c2_0"/>
    <junction id=":C_32_0" type="internal" x="4.20" y="-6.45" incLanes=":C_12_0" intLanes=":C_2_0 :C_5_0 :C_19_0 :C_22_0 :C_c1_0 :C_c2_0"/>
    <junction id=":C_33_0" type="internal" x="0.02" y="0.02" incLanes=":C_14_0 N_C_1 N_C_2" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_7_0 :C_8_0 :C_10_0 :C_11_0 :C_16_0 :C_19_0 :C_20_0 :C_22_0 :C_23_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_34_0" type="internal" x="3.51" y="-3.09" incLanes=":C_15_0 S_C_1" intLanes=":C_2_0 :C_5_0 :C_13_0 :C_14_0 :C_19_0 :C_22_0 :C_c1_0 :C_c2_0"/>
    <junction id=":C_35_0" type="internal" x="0.25" y="-4.07" incLanes=":C_17_0 N_C_1 N_C_2" intLanes=":C_0_0 :C_1_0 :C_2_0 :C_3_0 :C_4_0 :C_7_0 :C_8_0 :C_10_0 :C_11_0 :C_19_0 :C_20_0 :C_22_0 :C_23_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_36_0" type="internal" x="-6.45" y="-4.20" incLanes=":C_18_0" intLanes=":C_1_0 :C_4_0 :C_8_0 :C_11_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_37_0" type="internal" x="0.02" y="-0.02" incLanes=":C_20_0 E_C_1 E_C_2" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_22_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_38_0" type="internal" x="-3.09" y="-3.51" incLanes=":C_21_0 W_C_1" intLanes=":C_1_0 :C_4_0 :C_8_0 :C_11_0 :C_19_0 :C_20_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_39_0" type="internal" x="-4.07" y="-0.25" incLanes=":C_23_0 E_C_1 E_C_2" intLanes=":C_1_0 :C_2_0 :C_4_0 :C_5_0 :C_6_0 :C_7_0 :C_8_0 :C_9_0 :C_10_0 :C_13_0 :C_14_0 :C_16_0 :C_17_0 :C_c0_0 :C_c3_0"/>

    <connection from="E_C" to="C_N" fromLane="1" toLane="1" via=":C_6_0" tl="C" linkIndex="6" dir="r" state="o"/>
    <connection from="E_C" to="C_W" fromLane="1" toLane="1" via=":C_7_0" tl="C" linkIndex="7" dir="s" state="o"/>
    <connection from="E_C" to="C_S" fromLane="1" toLane="1" via=":C_8_0" tl="C" linkIndex="8" dir="l" state="o"/>
    <connection from="E_C" to="C_N" fromLane="2" toLane="2" via=":C_9_0" tl="C" linkIndex="9" dir="r" state="o"/>
    <connection from="E_C" to="C_W" fromLane="2" toLane="2" via=":C_10_0" tl="C" linkIndex="10" dir="s" state="o"/>
    <connection from="E_C" to="C_S" fromLane="2" toLane="2" via=":C_11_0" tl="C" linkIndex="11" dir="l" state="o"/>
    <connection from="N_C" to="C_W" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="N_C" to="C_S" fromLane="1" toLane="1" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="N_C" to="C_E" fromLane="1" toLane="1" via=":C_2_0" tl="C" linkIndex="2" dir="l" state="o"/>
    <connection from="N_C" to="C_W" fromLane="2" toLane="2" via=":C_3_0" tl="C" linkIndex="3" dir="r" state="o"/>
    <connection from="N_C" to="C_S" fromLane="2" toLane="2" via=":C_4_0" tl="C" linkIndex="4" dir="s" state="o"/>
    <connection from="N_C" to="C_E" fromLane="2" toLane="2" via=":C_5_0" tl="C" linkIndex="5" dir="l" state="o"/>
    <connection from="S_C" to="C_E" fromLane="1" toLane="1" via=":C_12_0" tl="C" linkIndex="12" dir="r" state="o"/>
    <connection from="S_C" to="C_N" fromLane="1" toLane="1" via=":C_13_0" tl="C" linkIndex="13" dir="s" state="o"/>
    <connection from="S_C" to="C_W" fromLane="1" toLane="1" via=":C_14_0" tl="C" linkIndex="14" dir="l" state="o"/>
    <connection from="S_C" to="C_E" fromLane="2" toLane="2" via=":C_15_0" tl="C" linkIndex="15" dir="r" state="o"/>
    <connection from="S_C" to="C_N" fromLane="2" toLane="2" via=":C_16_0" tl="C" linkIndex="16" dir="s" state="o"/>
    <connection from="S_C" to="C_W" fromLane="2" toLane="2" via=":C_17_0" tl="C" linkIndex="17" dir="l" state="o"/>
    <connection from="W_C" to="C_S" fromLane="1" toLane="1" via=":C_18_0" tl="C" linkIndex="18" dir="r" state="o"/>
    <connection from="W_C" to="C_E" fromLane="1" toLane="1" via=":C_19_0" tl="C" linkIndex="19" dir="s" state="o"/>
    <connection from="W_C" to="C_N" fromLane="1" toLane="1" via=":C_20_0" tl="C" linkIndex="20" dir="l" state="o"/>
    <connection from="W_C" to="C_S" fromLane="2" toLane="2" via=":C_21_0" tl="C" linkIndex="21" dir="r" state="o"/>
    <connection from="W_C" to="C_E" fromLane="2" toLane="2" via=":C_22_0" tl="C" linkIndex="22" dir="s" state="o"/>
    <connection from="W_C" to="C_N" fromLane="2" toLane="2" via=":C_23_0" tl="C" linkIndex="23" dir="l" state="o"/>

    <connection from=":C_0" to="C_W" fromLane="0" toLane="1" via=":C_24_0" dir="r" state="m"/>
    <connection from=":C_24" to="C_W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_1" to="C_S" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_2" to="C_E" fromLane="0" toLane="1" via=":C_25_0" dir="l" state="m"/>
    <connection from=":C_25" to="C_E" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_3" to="C_W" fromLane="0" toLane="2" via=":C_26_0" dir="r" state="m"/>
    <connection from=":C_26" to="C_W" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_4" to="C_S" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_5" to="C_E" fromLane="0" toLane="2" via=":C_27_0" dir="l" state="m"/>
    <connection from=":C_27" to="C_E" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_6" to="C_N" fromLane="0" toLane="1" via=":C_28_0" dir="r" state="m"/>
    <connection from=":C_28" to="C_N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_7" to="C_W" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_8" to="C_S" fromLane="0" toLane="1" via=":C_29_0" dir="l" state="m"/>
    <connection from=":C_29" to="C_S" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_9" to="C_N" fromLane="0" toLane="2" via=":C_30_0" dir="r" state="m"/>
    <connection from=":C_30" to="C_N" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_10" to="C_W" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_11" to="C_S" fromLane="0" toLane="2" via=":C_31_0" dir="l" state="m"/>
    <connection from=":C_31" to="C_S" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_12" to="C_E" fromLane="0" toLane="1" via=":C_32_0" dir="r" state="m"/>
    <connection from=":C_32" to="C_E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_13" to="C_N" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_14" to="C_W" fromLane="0" toLane="1" via=":C_33_0" dir="l" state="m"/>
    <connection from=":C_33" to="C_W" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_15" to="C_E" fromLane="0" toLane="2" via=":C_34_0" dir="r" state="m"/>
    <connection from=":C_34" to="C_E" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_16" to="C_N" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_17" to="C_W" fromLane="0" toLane="2" via=":C_35_0" dir="l" state="m"/>
    <connection from=":C_35" to="C_W" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_18" to="C_S" fromLane="0" toLane="1" via=":C_36_0" dir="r" state="m"/>
    <connection from=":C_36" to="C_S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_19" to="C_E" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_20" to="C_N" fromLane="0" toLane="1" via=":C_37_0" dir="l" state="m"/>
    <connection from=":C_37" to="C_N" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C_21" to="C_S" fromLane="0" toLane="2" via=":C_38_0" dir="r" state="m"/>
    <connection from=":C_38" to="C_S" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C_22" to="C_E" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C_23" to="C_N" fromLane="0" toLane="2" via=":C_39_0" dir="l" state="m"/>
    <connection from=":C_39" to="C_N" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c3" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c3" fromLane="0" toLane="0" tl="C" linkIndex="27" dir="s" state="M"/>
    <connection from=":C_w0" to="C_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N_C" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="24" dir="s" state="M"/>
    <connection from=":C_w1" to="C_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E_C" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" tl="C" linkIndex="25" dir="s" state="M"/>
    <connection from=":C_w2" to="C_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S_C" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w3" to=":C_c2" fromLane="0" toLane="0" tl="C" linkIndex="26" dir="s" state="M"/>
    <connection from=":C_w3" to="C_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W_C" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="E_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W_C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C_W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
