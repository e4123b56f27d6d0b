<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-140.00,-140.00,140.00,140.00" origBoundary="-140.00,-140.00,140.00,140.00" projParameter="!"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="140.00,4.70 140.00,6.70 140.00,-6.70 140.00,-4.70"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-4.70,140.00 -6.70,140.00 6.70,140.00 4.70,140.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="4.70,-140.00 6.70,-140.00 -6.70,-140.00 -4.70,-140.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-140.00,-4.70 -140.00,-6.70 -140.00,6.70 -140.00,4.70"/>
    </edge>
    <edge id=":rE_0" function="internal">
        <lane id=":rE_0_0" index="0" allow="bicycle" speed="7.39" length="5.00" width="1.50" shape="26.28,3.95 25.00,4.07 23.83,4.42 22.75,5.00 21.77,5.82"/>
        <lane id=":rE_0_1" index="1" disallow="pedestrian" speed="8.74" length="6.85" width="3.20" shape="26.28,1.60 24.54,1.76 22.93,2.24 21.45,3.04 20.11,4.15"/>
    </edge>
    <edge id=":rE_2" function="internal">
        <lane id=":rE_2_0" index="0" allow="bicycle" speed="7.39" length="0.66" width="1.50" shape="21.77,-5.82 22.28,-5.40"/>
    </edge>
    <edge id=":rE_3" function="internal">
        <lane id=":rE_3_0" index="0" allow="bicycle" speed="7.60" length="13.27" width="1.50" shape="21.77,-5.82 23.95,-2.91 24.68,-0.00 23.95,2.91 21.77,5.82"/>
    </edge>
    <edge id=":rE_4" function="internal">
        <lane id=":rE_4_0" index="0" disallow="pedestrian" speed="8.74" length="2.68" width="3.20" shape="20.11,-4.15 21.45,-3.04 22.28,-2.59"/>
    </edge>
    <edge id=":rE_5" function="internal">
        <lane id=":rE_5_0" index="0" disallow="pedestrian" speed="6.65" length="9.48" width="3.20" shape="20.11,-4.15 21.67,-2.08 22.19,0.00 21.67,2.08 20.11,4.15"/>
    </edge>
    <edge id=":rE_6" function="internal">
        <lane id=":rE_6_0" index="0" allow="bicycle" speed="7.39" length="4.35" width="1.50" shape="22.28,-5.40 22.75,-5.00 23.83,-4.42 25.00,-4.07 26.28,-3.95"/>
    </edge>
    <edge id=":rE_7" function="internal">
        <lane id=":rE_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.17" width="3.20" shape="22.28,-2.59 22.93,-2.24 24.54,-1.76 26.28,-1.60"/>
    </edge>
    <edge id=":rE_c0" function="crossing" crossingEdges="rE_E E_rE">
        <lane id=":rE_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="24.28,-4.70 24.28,4.70" outlineShape="26.28,-4.70 26.28,4.80 22.46,6.51 23.71,7.76 26.28,6.70 26.28,4.80 22.28,4.70 22.28,-4.70 22.46,-6.51 22.30,-6.35 22.87,-5.84 23.47,-5.43 24.12,-5.11 24.80,-4.88 25.52,-4.75"/>
    </edge>
    <edge id=":rE_w0" function="walkingarea">
        <lane id=":rE_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="22.30,6.35 23.71,7.76 26.28,6.70 26.28,4.70 25.52,4.75 24.80,4.88 24.12,5.11 23.47,5.43 22.87,5.84"/>
    </edge>
    <edge id=":rE_w1" function="walkingarea">
        <lane id=":rE_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="26.28,-4.70 26.28,-6.70 23.71,-7.76 22.30,-6.35 22.87,-5.84 23.47,-5.43 24.12,-5.11 24.80,-4.88 25.52,-4.75"/>
    </edge>
    <edge id=":rN_0" function="internal">
        <lane id=":rN_0_0" index="0" allow="bicycle" speed="7.39" length="5.00" width="1.50" shape="-3.95,26.28 -4.07,25.00 -4.42,23.83 -5.00,22.75 -5.82,21.77"/>
        <lane id=":rN_0_1" index="1" disallow="pedestrian" speed="8.74" length="6.85" width="3.20" shape="-1.60,26.28 -1.76,24.54 -2.24,22.93 -3.04,21.45 -4.15,20.11"/>
    </edge>
    <edge id=":rN_2" function="internal">
        <lane id=":rN_2_0" index="0" allow="bicycle" speed="7.39" length="0.66" width="1.50" shape="5.82,21.77 5.40,22.28"/>
    </edge>
    <edge id=":rN_3" function="internal">
        <lane id=":rN_3_0" index="0" allow="bicycle" speed="7.60" length="13.27" width="1.50" shape="5.82,21.77 2.91,23.95 0.00,24.68 -2.91,23.95 -5.82,21.77"/>
    </edge>
    <edge id=":rN_4" function="internal">
        <lane id=":rN_4_0" index="0" disallow="pedestrian" speed="8.74" length="2.68" width="3.20" shape="4.15,20.11 3.04,21.45 2.59,22.28"/>
    </edge>
    <edge id=":rN_5" function="internal">
        <lane id=":rN_5_0" index="0" disallow="pedestrian" speed="6.65" length="9.48" width="3.20" shape="4.15,20.11 2.08,21.67 0.00,22.19 -2.08,21.67 -4.15,20.11"/>
    </edge>
    <edge id=":rN_6" function="internal">
        <lane id=":rN_6_0" index="0" allow="bicycle" speed="7.39" length="4.35" width="1.50" shape="5.40,22.28 5.00,22.75 4.42,23.83 4.07,25.00 3.95,26.28"/>
    </edge>
    <edge id=":rN_7" function="internal">
        <lane id=":rN_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.17" width="3.20" shape="2.59,22.28 2.24,22.93 1.76,24.54 1.60,26.28"/>
    </edge>
    <edge id=":rN_c0" function="crossing" crossingEdges="rN_N N_rN">
        <lane id=":rN_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="4.70,24.28 -4.70,24.28" outlineShape="4.70,26.28 -4.80,26.28 -6.51,22.46 -7.76,23.71 -6.70,26.28 -4.80,26.28 -4.70,22.28 4.70,22.28 6.51,22.46 6.35,22.30 5.84,22.87 5.43,23.47 5.11,24.12 4.88,24.80 4.75,25.52"/>
    </edge>
    <edge id=":rN_w0" function="walkingarea">
        <lane id=":rN_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-6.35,22.30 -7.76,23.71 -6.70,26.28 -4.70,26.28 -4.75,25.52 -4.88,24.80 -5.11,24.12 -5.43,23.47 -5.84,22.87"/>
    </edge>
    <edge id=":rN_w1" function="walkingarea">
        <lane id=":rN_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="4.70,26.28 6.70,26.28 7.76,23.71 6.35,22.30 5.84,22.87 5.43,23.47 5.11,24.12 4.88,24.80 4.75,25.52"/>
    </edge>
    <edge id=":rS_0" function="internal">
        <lane id=":rS_0_0" index="0" allow="bicycle" speed="7.39" length="5.00" width="1.50" shape="3.95,-26.28 4.07,-25.00 4.42,-23.83 5.00,-22.75 5.82,-21.77"/>
        <lane id=":rS_0_1" index="1" disallow="pedestrian" speed="8.74" length="6.85" width="3.20" shape="1.60,-26.28 1.76,-24.54 2.24,-22.93 3.04,-21.45 4.15,-20.11"/>
    </edge>
    <edge id=":rS_2" function="internal">
        <lane id=":rS_2_0" index="0" allow="bicycle" speed="7.39" length="0.66" width="1.50" shape="-5.82,-21.77 -5.40,-22.28"/>
    </edge>
    <edge id=":rS_3" function="internal">
        <lane id=":rS_3_0" index="0" allow="bicycle" speed="7.60" length="13.27" width="1.50" shape="-5.82,-21.77 -2.91,-23.95 -0.00,-24.68 2.91,-23.95 5.82,-21.77"/>
    </edge>
    <edge id=":rS_4" function="internal">
        <lane id=":rS_4_0" index="0" disallow="pedestrian" speed="8.74" length="2.68" width="3.20" shape="-4.15,-20.11 -3.04,-21.45 -2.59,-22.28"/>
    </edge>
    <edge id=":rS_5" function="internal">
        <lane id=":rS_5_0" index="0" disallow="pedestrian" speed="6.65" length="9.48" width="3.20" shape="-4.15,-20.11 -2.08,-21.67 0.00,-22.19 2.08,-21.67 4.15,-20.11"/>
    </edge>
    <edge id=":rS_6" function="internal">
        <lane id=":rS_6_0" index="0" allow="bicycle" speed="7.39" length="4.35" width="1.50" shape="-5.40,-22.28 -5.00,-22.75 -4.42,-23.83 -4.07,-25.00 -3.95,-26.28"/>
    </edge>
    <edge id=":rS_7" function="internal">
        <lane id=":rS_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.17" width="3.20" shape="-2.59,-22.28 -2.24,-22.93 -1.76,-24.54 -1.60,-26.28"/>
    </edge>
    <edge id=":rS_c0" function="crossing" crossingEdges="rS_S S_rS">
        <lane id=":rS_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-4.70,-24.28 4.70,-24.28" outlineShape="-4.70,-26.28 4.80,-26.28 6.51,-22.46 7.76,-23.71 6.70,-26.28 4.80,-26.28 4.70,-22.28 -4.70,-22.28 -6.51,-22.46 -6.35,-22.30 -5.84,-22.87 -5.43,-23.47 -5.11,-24.12 -4.88,-24.80 -4.75,-25.52"/>
    </edge>
    <edge id=":rS_w0" function="walkingarea">
        <lane id=":rS_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="6.35,-22.30 7.76,-23.71 6.70,-26.28 4.70,-26.28 4.75,-25.52 4.88,-24.80 5.11,-24.12 5.43,-23.47 5.84,-22.87"/>
    </edge>
    <edge id=":rS_w1" function="walkingarea">
        <lane id=":rS_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-4.70,-26.28 -6.70,-26.28 -7.76,-23.71 -6.35,-22.30 -5.84,-22.87 -5.43,-23.47 -5.11,-24.12 -4.88,-24.80 -4.75,-25.52"/>
    </edge>
    <edge id=":rW_0" function="internal">
        <lane id=":rW_0_0" index="0" allow="bicycle" speed="7.39" length="0.66" width="1.50" shape="-21.77,5.82 -22.28,5.40"/>
    </edge>
    <edge id=":rW_1" function="internal">
        <lane id=":rW_1_0" index="0" allow="bicycle" speed="7.60" length="13.27" width="1.50" shape="-21.77,5.82 -23.95,2.91 -24.68,0.00 -23.95,-2.91 -21.77,-5.82"/>
    </edge>
    <edge id=":rW_2" function="internal">
        <lane id=":rW_2_0" index="0" disallow="pedestrian" speed="8.74" length="2.68" width="3.20" shape="-20.11,4.15 -21.45,3.04 -22.28,2.59"/>
    </edge>
    <edge id=":rW_3" function="internal">
        <lane id=":rW_3_0" index="0" disallow="pedestrian" speed="6.65" length="9.48" width="3.20" shape="-20.11,4.15 -21.67,2.08 -22.19,0.00 -21.67,-2.08 -20.11,-4.15"/>
    </edge>
    <edge id=":rW_6" function="internal">
        <lane id=":rW_6_0" index="0" allow="bicycle" speed="7.39" length="4.35" width="1.50" shape="-22.28,5.40 -22.75,5.00 -23.83,4.42 -25.00,4.07 -26.28,3.95"/>
    </edge>
    <edge id=":rW_7" function="internal">
        <lane id=":rW_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.17" width="3.20" shape="-22.28,2.59 -22.93,2.24 -24.54,1.76 -26.28,1.60"/>
    </edge>
    <edge id=":rW_4" function="internal">
        <lane id=":rW_4_0" index="0" allow="bicycle" speed="7.39" length="5.00" width="1.50" shape="-26.28,-3.95 -25.00,-4.07 -23.83,-4.42 -22.75,-5.00 -21.77,-5.82"/>
        <lane id=":rW_4_1" index="1" disallow="pedestrian" speed="8.74" length="6.85" width="3.20" shape="-26.28,-1.60 -24.54,-1.76 -22.93,-2.24 -21.45,-3.04 -20.11,-4.15"/>
    </edge>
    <edge id=":rW_c0" function="crossing" crossingEdges="rW_W W_rW">
        <lane id=":rW_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-24.28,4.70 -24.28,-4.70" outlineShape="-26.28,4.70 -26.28,-4.80 -22.46,-6.51 -23.71,-7.76 -26.28,-6.70 -26.28,-4.80 -22.28,-4.70 -22.28,4.70 -22.46,6.51 -22.30,6.35 -22.87,5.84 -23.47,5.43 -24.12,5.11 -24.80,4.88 -25.52,4.75"/>
    </edge>
    <edge id=":rW_w0" function="walkingarea">
        <lane id=":rW_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-26.28,4.70 -26.28,6.70 -23.71,7.76 -22.30,6.35 -22.87,5.84 -23.47,5.43 -24.12,5.11 -24.80,4.88 -25.52,4.75"/>
    </edge>
    <edge id=":rW_w1" function="walkingarea">
        <lane id=":rW_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-22.30,-6.35 -23.71,-7.76 -26.28,-6.70 -26.28,-4.70 -25.52,-4.75 -24.80,-4.88 -24.12,-5.11 -23.47,-5.43 -22.87,-5.84"/>
    </edge>

    <edge id="E_rE" from="E" to="rE" priority="1">
        <lane id="E_rE_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="140.00,5.70 26.28,5.70"/>
        <lane id="E_rE_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="140.00,3.95 26.28,3.95"/>
        <lane id="E_rE_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="140.00,1.60 26.28,1.60"/>
    </edge>
    <edge id="N_rN" from="N" to="rN" priority="1">
        <lane id="N_rN_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="-5.70,140.00 -5.70,26.28"/>
        <lane id="N_rN_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="-3.95,140.00 -3.95,26.28"/>
        <lane id="N_rN_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="-1.60,140.00 -1.60,26.28"/>
    </edge>
    <edge id="S_rS" from="S" to="rS" priority="1">
        <lane id="S_rS_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="5.70,-140.00 5.70,-26.28"/>
        <lane id="S_rS_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="3.95,-140.00 3.95,-26.28"/>
        <lane id="S_rS_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="1.60,-140.00 1.60,-26.28"/>
    </edge>
    <edge id="W_rW" from="W" to="rW" priority="1">
        <lane id="W_rW_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="-140.00,-5.70 -26.28,-5.70"/>
        <lane id="W_rW_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="-140.00,-3.95 -26.28,-3.95"/>
        <lane id="W_rW_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="-140.00,-1.60 -26.28,-1.60"/>
    </edge>
    <edge id="rE_E" from="rE" to="E" priority="1">
        <lane id="rE_E_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="26.28,-5.70 140.00,-5.70"/>
        <lane id="rE_E_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="26.28,-3.95 140.00,-3.95"/>
        <lane id="rE_E_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="26.28,-1.60 140.00,-1.60"/>
    </edge>
    <edge id="rE_rN" from="rE" to="rN" priority="1">
        <lane id="rE_rN_0" index="0" allow="pedestrian" speed="13.89" length="22.56" width="2.00" shape="23.01,7.05 7.05,23.01"/>
        <lane id="rE_rN_1" index="1" allow="bicycle" speed="13.89" length="22.56" width="1.50" shape="21.77,5.82 5.82,21.77"/>
        <lane id="rE_rN_2" index="2" disallow="pedestrian" speed="13.89" length="22.56" width="3.20" shape="20.11,4.15 4.15,20.11"/>
    </edge>
    <edge id="rN_N" from="rN" to="N" priority="1">
        <lane id="rN_N_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="5.70,26.28 5.70,140.00"/>
        <lane id="rN_N_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="3.95,26.28 3.95,140.00"/>
        <lane id="rN_N_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="1.60,26.28 1.60,140.00"/>
    </edge>
    <edge id="rN_rW" from="rN" to="rW" priority="1">
        <lane id="rN_rW_0" index="0" allow="pedestrian" speed="13.89" length="22.56" width="2.00" shape="-7.05,23.01 -23.01,7.05"/>
        <lane id="rN_rW_1" index="1" allow="bicycle" speed="13.89" length="22.56" width="1.50" shape="-5.82,21.77 -21.77,5.82"/>
        <lane id="rN_rW_2" index="2" disallow="pedestrian" speed="13.89" length="22.56" width="3.20" shape="-4.15,20.11 -20.11,4.15"/>
    </edge>
    <edge id="rS_S" from="rS" to="S" priority="1">
        <lane id="rS_S_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="-5.70,-26.28 -5.70,-140.00"/>
        <lane id="rS_S_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="-3.95,-26.28 -3.95,-140.00"/>
        <lane id="rS_S_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="-1.60,-26.28 -1.60,-140.00"/>
    </edge>
    <edge id="rS_rE" from="rS" to="rE" priority="1">
        <lane id="rS_rE_0" index="0" allow="pedestrian" speed="13.89" length="22.56" width="2.00" shape="7.05,-23.01 23.01,-7.05"/>
        <lane id="rS_rE_1" index="1" allow="bicycle" speed="13.89" length="22.56" width="1.50" shape="5.82,-21.77 21.77,-5.82"/>
        <lane id="rS_rE_2" index="2" disallow="pedestrian" speed="13.89" length="22.56" width="3.20" shape="4.15,-20.11 20.11,-4.15"/>
    </edge>
    <edge id="rW_W" from="rW" to="W" priority="1">
        <lane id="rW_W_0" index="0" allow="pedestrian" speed="13.89" length="113.72" width="2.00" shape="-26.28,5.70 -140.00,5.70"/>
        <lane id="rW_W_1" index="1" allow="bicycle" speed="13.89" length="113.72" width="1.50" shape="-26.28,3.95 -140.00,3.95"/>
        <lane id="rW_W_2" index="2" disallow="pedestrian" speed="13.89" length="113.72" width="3.20" shape="-26.28,1.60 -140.00,1.60"/>
    </edge>
    <edge id="rW_rS" from="rW" to="rS" priority="1">
        <lane id="rW_rS_0" index="0" allow="pedestrian" speed="13.89" length="22.56" width="2.00" shape="-23.01,-7.05 -7.05,-23.01"/>
        <lane id="rW_rS_1" index="1" allow="bicycle" speed="13.89" length="22.56" width="1.50" shape="-21.77,-5.82 -5.82,-21.77"/>
        <lane id="rW_rS_2" index="2" disallow="pedestrian" speed="13.89" length="22.56" width="3.20" shape="-20.11,-4.15 -4.15,-20.11"/>
    </edge>

    <junction id="E" type="dead_end" x="140.00" y="0.00" incLanes="rE_E_0 rE_E_1 rE_E_2" intLanes="" shape="140.00,0.00 140.00,-6.70 140.00,0.00"/>
    <junction id="N" type="dead_end" x="0.00" y="140.00" incLanes="rN_N_0 rN_N_1 rN_N_2" intLanes="" shape="0.00,140.00 6.70,140.00 0.00,140.00"/>
    <junction id="S" type="dead_end" x="0.00" y="-140.00" incLanes="rS_S_0 rS_S_1 rS_S_2" intLanes="" shape="0.00,-140.00 -6.70,-140.00 0.00,-140.00"/>
    <junction id="W" type="dead_end" x="-140.00" y="0.00" incLanes="rW_W_0 rW_W_1 rW_W_2" intLanes="" shape="-140.00,0.00 -140.00,6.70 -140.00,0.00"/>
    <junction id="rE" type="priority" x="22.00" y="0.00" incLanes="E_rE_0 E_rE_1 E_rE_2 rS_rE_0 rS_rE_1 rS_rE_2 :rE_w1_0" intLanes=":rE_0_0 :rE_0_1 :rE_6_0 :rE_3_0 :rE_7_0 :rE_5_0 :rE_c0_0" shape="26.28,6.70 26.28,-6.70 25.32,-6.82 24.89,-6.97 24.47,-7.17 24.08,-7.44 23.71,-7.76 18.98,-3.02 20.32,-1.01 20.49,-0.00 20.32,1.01 19.82,2.02 18.98,3.02 23.71,7.76 24.47,7.17 24.89,6.97 25.32,6.82 25.79,6.73">
        <request index="0" response="1001000" foes="1001000" cont="0"/>
        <request index="1" response="1101000" foes="1101000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="0000000" foes="0010011" cont="0"/>
        <request index="4" response="1001000" foes="1001000" cont="1"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0010111" cont="0"/>
    </junction>
    <junction id="rN" type="priority" x="0.00" y="22.00" incLanes="N_rN_0 N_rN_1 N_rN_2 rE_rN_0 rE_rN_1 rE_rN_2 :rN_w1_0" intLanes=":rN_0_0 :rN_0_1 :rN_6_0 :rN_3_0 :rN_7_0 :rN_5_0 :rN_c0_0" shape="-6.70,26.28 6.70,26.28 6.82,25.32 6.97,24.89 7.17,24.47 7.44,24.08 7.76,23.71 3.02,18.98 1.01,20.32 0.00,20.49 -1.01,20.32 -2.02,19.82 -3.02,18.98 -7.76,23.71 -7.17,24.47 -6.97,24.89 -6.82,25.32 -6.73,25.79">
        <request index="0" response="1001000" foes="1001000" cont="0"/>
        <request index="1" response="1101000" foes="1101000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="0000000" foes="0010011" cont="0"/>
        <request index="4" response="1001000" foes="1001000" cont="1"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0010111" cont="0"/>
    </junction>
    <junction id="rS" type="priority" x="0.00" y="-22.00" incLanes="S_rS_0 S_rS_1 S_rS_2 rW_rS_0 rW_rS_1 rW_rS_2 :rS_w1_0" intLanes=":rS_0_0 :rS_0_1 :rS_6_0 :rS_3_0 :rS_7_0 :rS_5_0 :rS_c0_0" shape="3.02,-18.98 7.76,-23.71 7.17,-24.47 6.97,-24.89 6.82,-25.32 6.73,-25.79 6.70,-26.28 -6.70,-26.28 -6.82,-25.32 -6.97,-24.89 -7.17,-24.47 -7.44,-24.08 -7.76,-23.71 -3.02,-18.98 -1.01,-20.32 -0.00,-20.49 1.01,-20.32 2.02,-19.82">
        <request index="0" response="1001000" foes="1001000" cont="0"/>
        <request index="1" response="1101000" foes="1101000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="1"/>
        <request index="3" response="0000000" foes="0010011" cont="0"/>
        <request index="4" response="1001000" foes="1001000" cont="1"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0010111" cont="0"/>
    </junction>
    <junction id="rW" type="priority" x="-22.00" y="0.00" incLanes="rN_rW_0 rN_rW_1 rN_rW_2 W_rW_0 W_rW_1 W_rW_2 :rW_w0_0" intLanes=":rW_6_0 :rW_1_0 :rW_7_0 :rW_3_0 :rW_4_0 :rW_4_1 :rW_c0_0" shape="-23.71,7.76 -18.98,3.02 -20.32,1.01 -20.49,0.00 -20.32,-1.01 -19.82,-2.02 -18.98,-3.02 -23.71,-7.76 -24.47,-7.17 -24.89,-6.97 -25.32,-6.82 -25.79,-6.73 -26.28,-6.70 -26.28,6.70 -25.32,6.82 -24.89,6.97 -24.47,7.17 -24.08,7.44">
        <request index="0" response="1000000" foes="1000000" cont="1"/>
        <request index="1" response="0000000" foes="0110100" cont="0"/>
        <request index="2" response="1000010" foes="1000010" cont="1"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000010" foes="1000010" cont="0"/>
        <request index="5" response="1001010" foes="1001010" cont="0"/>
        <request index="6" response="0000000" foes="0110101" cont="0"/>
    </junction>

    <junction id=":rE_6_0" type="internal" x="22.28" y="-5.40" incLanes=":rE_2_0" intLanes=":rE_c0_0"/>
    <junction id=":rE_7_0" type="internal" x="22.28" y="-2.59" incLanes=":rE_4_0 rS_rE_1" intLanes=":rE_3_0 :rE_c0_0"/>
    <junction id=":rN_6_0" type="internal" x="5.40" y="22.28" incLanes=":rN_2_0" intLanes=":rN_c0_0"/>
    <junction id=":rN_7_0" type="internal" x="2.59" y="22.28" incLanes=":rN_4_0 rE_rN_1" intLanes=":rN_3_0 :rN_c0_0"/>
    <junction id=":rS_6_0" type="internal" x="-5.40" y="-22.28" incLanes=":rS_2_0" intLanes=":rS_c0_0"/>
    <junction id=":rS_7_0" type="internal" x="-2.59" y="-22.28" incLanes=":rS_4_0 rW_rS_1" intLanes=":rS_3_0 :rS_c0_0"/>
    <junction id=":rW_6_0" type="internal" x="-22.28" y="5.40" incLanes=":rW_0_0" intLanes=":rW_c0_0"/>
    <junction id=":rW_7_0" type="internal" x="-22.28" y="2.59" incLanes=":rW_2_0 rN_rW_1" intLanes=":rW_1_0 :rW_c0_0"/>

    <connection from="E_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="E_rE" to="rE_rN" fromLane="2" toLane="2" via=":rE_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="N_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="N_rN" to="rN_rW" fromLane="2" toLane="2" via=":rN_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="S_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="S_rS" to="rS_rE" fromLane="2" toLane="2" via=":rS_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="W_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="W_rW" to="rW_rS" fromLane="2" toLane="2" via=":rW_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="rE_rN" to="rN_N" fromLane="1" toLane="1" via=":rN_2_0" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_rW" fromLane="1" toLane="1" via=":rN_3_0" dir="s" state="M"/>
    <connection from="rE_rN" to="rN_N" fromLane="2" toLane="2" via=":rN_4_0" dir="r" state="m"/>
    <connection from="rE_rN" to="rN_rW" fromLane="2" toLane="2" via=":rN_5_0" dir="s" state="M"/>
    <connection from="rN_rW" to="rW_W" fromLane="1" toLane="1" via=":rW_0_0" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_rS" fromLane="1" toLane="1" via=":rW_1_0" dir="s" state="M"/>
    <connection from="rN_rW" to="rW_W" fromLane="2" toLane="2" via=":rW_2_0" dir="r" state="m"/>
    <connection from="rN_rW" to="rW_rS" fromLane="2" toLane="2" via=":rW_3_0" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_E" fromLane="1" toLane="1" via=":rE_2_0" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_rN" fromLane="1" toLane="1" via=":rE_3_0" dir="s" state="M"/>
    <connection from="rS_rE" to="rE_E" fromLane="2" toLane="2" via=":rE_4_0" dir="r" state="m"/>
    <connection from="rS_rE" to="rE_rN" fromLane="2" toLane="2" via=":rE_5_0" dir="s" state="M"/>
    <connection from="rW_rS" to="rS_S" fromLane="1" toLane="1" via=":rS_2_0" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_rE" fromLane="1" toLane="1" via=":rS_3_0" dir="s" state="M"/>
    <connection from="rW_rS" to="rS_S" fromLane="2" toLane="2" via=":rS_4_0" dir="r" state="m"/>
    <connection from="rW_rS" to="rS_rE" fromLane="2" toLane="2" via=":rS_5_0" dir="s" state="M"/>

    <connection from=":rE_0" to="rE_rN" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rE_0" to="rE_rN" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":rE_2" to="rE_E" fromLane="0" toLane="1" via=":rE_6_0" dir="r" state="m"/>
    <connection from=":rE_6" to="rE_E" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rE_3" to="rE_rN" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rE_4" to="rE_E" fromLane="0" toLane="2" via=":rE_7_0" dir="r" state="m"/>
    <connection from=":rE_7" to="rE_E" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":rE_5" to="rE_rN" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rN_0" to="rN_rW" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":rN_2" to="rN_N" fromLane="0" toLane="1" via=":rN_6_0" dir="r" state="m"/>
    <connection from=":rN_6" to="rN_N" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rN_3" to="rN_rW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rN_4" to="rN_N" fromLane="0" toLane="2" via=":rN_7_0" dir="r" state="m"/>
    <connection from=":rN_7" to="rN_N" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":rN_5" to="rN_rW" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rS_0" to="rS_rE" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":rS_2" to="rS_S" fromLane="0" toLane="1" via=":rS_6_0" dir="r" state="m"/>
    <connection from=":rS_6" to="rS_S" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rS_3" to="rS_rE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rS_4" to="rS_S" fromLane="0" toLane="2" via=":rS_7_0" dir="r" state="m"/>
    <connection from=":rS_7" to="rS_S" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":rS_5" to="rS_rE" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":rW_0" to="rW_W" fromLane="0" toLane="1" via=":rW_6_0" dir="r" state="m"/>
    <connection from=":rW_6" to="rW_W" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rW_1" to="rW_rS" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rW_2" to="rW_W" fromLane="0" toLane="2" via=":rW_7_0" dir="r" state="m"/>
    <connection from=":rW_7" to="rW_W" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":rW_3" to="rW_rS" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":rW_4" to="rW_rS" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rW_4" to="rW_rS" fromLane="1" toLane="2" dir="r" state="M"/>

    <connection from=":E_w0" to="E_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rE_E" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="N_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_N" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="S_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rS_S" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="W_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_W" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_c0" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w0" to="rE_rN" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E_rE" to=":rE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to=":rE_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rE_w1" to="rE_E" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rS_rE" to=":rE_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_c0" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w0" to="rN_rW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N_rN" to=":rN_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to=":rN_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rN_w1" to="rN_N" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rE_rN" to=":rN_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_c0" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w0" to="rS_rE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S_rS" to=":rS_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to=":rS_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rS_w1" to="rS_S" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rW_rS" to=":rS_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_c0" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to=":rW_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w0" to="rW_W" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rN_rW" to=":rW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rW_w1" to="rW_rS" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W_rW" to=":rW_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rE rN rS rW" edges="rE_rN rN_rW rS_rE rW_rS"/>

</net>
