<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-300.00,-120.00,420.00,120.00" origBoundary="-300.00,-120.00,420.00,120.00" projParameter="!"/>

    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.30" width="2.50" shape="-300.00,-7.90 -300.00,-10.40 -300.00,10.40 -300.00,7.90"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" allow="bicycle" speed="5.71" length="7.26" width="1.50" shape="-123.95,11.90 -124.22,9.82 -125.01,8.34 -126.34,7.45 -128.20,7.15"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" allow="bicycle" speed="13.89" length="23.80" width="1.50" shape="-123.95,11.90 -123.95,-11.90"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" allow="bicycle" speed="10.15" length="24.04" width="1.50" shape="-123.95,11.90 -122.91,5.75 -120.15,-0.45 -116.26,-5.23 -111.80,-7.15"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" allow="bus" speed="7.13" length="11.05" width="3.20" shape="-121.60,11.90 -122.01,8.79 -123.25,6.57 -125.31,5.24 -128.20,4.80"/>
        <lane id=":A1_3_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="13.76" width="3.20" shape="-121.60,11.90 -122.01,7.39 -123.25,4.17 -125.31,2.24 -128.20,1.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.80" width="3.20" shape="-121.60,11.90 -121.60,-11.90"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="17.86" width="3.20" shape="-121.60,11.90 -120.76,7.44 -118.54,3.06 -115.40,-0.27 -111.80,-1.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="-111.80,7.15 -113.66,7.45 -114.34,7.90"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="-111.80,7.15 -128.20,7.15"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" allow="bicycle" speed="10.15" length="11.51" width="1.50" shape="-111.80,7.15 -116.26,5.23 -120.15,0.45 -120.35,-0.00"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" allow="bus" speed="13.89" length="16.40" width="3.20" shape="-111.80,4.80 -128.20,4.80"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="2.96" width="3.20" shape="-111.80,1.60 -114.69,2.24"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.40" width="3.20" shape="-111.80,1.60 -128.20,1.60"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="3.71" width="3.20" shape="-111.80,1.60 -115.28,0.31"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="-114.34,7.90 -114.99,8.34 -115.78,9.82 -116.05,11.90"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" allow="bicycle" speed="10.15" length="12.53" width="1.50" shape="-120.35,-0.00 -122.91,-5.75 -123.95,-11.90"/>
    </edge>
    <edge id=":A1_30" function="internal">
        <lane id=":A1_30_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.80" width="3.20" shape="-114.69,2.24 -116.75,4.17 -117.99,7.39 -118.40,11.90"/>
    </edge>
    <edge id=":A1_31" function="internal">
        <lane id=":A1_31_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="14.15" width="3.20" shape="-115.28,0.31 -115.40,0.27 -118.54,-3.06 -120.76,-7.44 -121.60,-11.90"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" allow="bicycle" speed="5.71" length="7.26" width="1.50" shape="-116.05,-11.90 -115.78,-9.82 -114.99,-8.34 -113.66,-7.45 -111.80,-7.15"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" allow="bicycle" speed="13.89" length="23.80" width="1.50" shape="-116.05,-11.90 -116.05,11.90"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" allow="bicycle" speed="10.15" length="24.04" width="1.50" shape="-116.05,-11.90 -117.09,-5.75 -119.85,0.45 -123.74,5.23 -128.20,7.15"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" allow="bus" speed="7.13" length="11.05" width="3.20" shape="-118.40,-11.90 -117.99,-8.79 -116.75,-6.58 -114.69,-5.24 -111.80,-4.80"/>
        <lane id=":A1_17_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="13.76" width="3.20" shape="-118.40,-11.90 -117.99,-7.39 -116.75,-4.17 -114.69,-2.24 -111.80,-1.60"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" disallow="pedestrian" speed="13.89" length="23.80" width="3.20" shape="-118.40,-11.90 -118.40,11.90"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="17.86" width="3.20" shape="-118.40,-11.90 -119.24,-7.44 -121.46,-3.06 -124.60,0.27 -128.20,1.60"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="-128.20,-7.15 -126.34,-7.45 -125.66,-7.90"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="-128.20,-7.15 -111.80,-7.15"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" allow="bicycle" speed="10.15" length="11.51" width="1.50" shape="-128.20,-7.15 -123.74,-5.23 -119.85,-0.45 -119.65,0.00"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" allow="bus" speed="13.89" length="16.40" width="3.20" shape="-128.20,-4.80 -111.80,-4.80"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="2.96" width="3.20" shape="-128.20,-1.60 -125.31,-2.24"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.40" width="3.20" shape="-128.20,-1.60 -111.80,-1.60"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="3.71" width="3.20" shape="-128.20,-1.60 -124.72,-0.31"/>
    </edge>
    <edge id=":A1_32" function="internal">
        <lane id=":A1_32_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="-125.66,-7.90 -125.01,-8.34 -124.22,-9.82 -123.95,-11.90"/>
    </edge>
    <edge id=":A1_33" function="internal">
        <lane id=":A1_33_0" index="0" allow="bicycle" speed="10.15" length="12.53" width="1.50" shape="-119.65,0.00 -117.09,5.75 -116.05,11.90"/>
    </edge>
    <edge id=":A1_34" function="internal">
        <lane id=":A1_34_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.80" width="3.20" shape="-125.31,-2.24 -123.25,-4.17 -122.01,-7.39 -121.60,-11.90"/>
    </edge>
    <edge id=":A1_35" function="internal">
        <lane id=":A1_35_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="14.15" width="3.20" shape="-124.72,-0.31 -124.60,-0.27 -121.46,3.06 -119.24,7.44 -118.40,11.90"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1_A1n A1n_A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-115.30,9.90 -124.70,9.90" outlineShape="-115.20,11.90 -124.80,11.90 -124.80,10.68 -125.09,9.68 -125.58,8.90 -126.26,8.34 -126.79,8.14 -124.70,7.90 -115.30,7.90 -113.21,8.14 -113.74,8.34 -114.42,8.90 -114.91,9.68 -115.20,10.68"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1_A2 A2_A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="-113.80,-7.90 -113.80,7.90" outlineShape="-111.80,-8.00 -111.80,8.00 -112.87,8.01 -113.74,8.34 -114.42,8.90 -114.91,9.68 -115.04,10.12 -115.80,7.90 -115.80,-7.90 -115.04,-10.12 -114.91,-9.68 -114.42,-8.90 -113.74,-8.34 -112.87,-8.01"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1_A1s A1s_A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-124.70,-9.90 -115.30,-9.90" outlineShape="-124.80,-11.90 -115.20,-11.90 -115.20,-10.68 -114.91,-9.68 -114.42,-8.90 -113.74,-8.34 -113.21,-8.14 -115.30,-7.90 -124.70,-7.90 -126.79,-8.14 -126.26,-8.34 -125.58,-8.90 -125.09,-9.68 -124.80,-10.68"/>
    </edge>
    <edge id=":A1_c3" function="crossing" crossingEdges="A1_A0 A0_A1">
        <lane id=":A1_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="-126.20,7.90 -126.20,-7.90" outlineShape="-128.20,8.00 -128.20,-8.00 -127.13,-8.01 -126.26,-8.34 -125.58,-8.90 -125.09,-9.68 -124.96,-10.12 -124.20,-7.90 -124.20,7.90 -124.96,10.12 -125.09,9.68 -125.58,8.90 -126.26,8.34 -127.13,8.01"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="-128.20,7.90 -128.20,10.40 -126.70,11.90 -124.70,11.90 -124.80,10.68 -125.09,9.68 -125.58,8.90 -126.26,8.34 -127.13,8.01"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="-115.30,11.90 -113.30,11.90 -111.80,10.40 -111.80,7.90 -112.87,8.01 -113.74,8.34 -114.42,8.90 -114.91,9.68 -115.20,10.68"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="-111.80,-7.90 -111.80,-10.40 -113.30,-11.90 -115.30,-11.90 -115.20,-10.68 -114.91,-9.68 -114.42,-8.90 -113.74,-8.34 -112.87,-8.01"/>
    </edge>
    <edge id=":A1_w3" function="walkingarea">
        <lane id=":A1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="-124.70,-11.90 -126.70,-11.90 -128.20,-10.40 -128.20,-7.90 -127.13,-8.01 -126.26,-8.34 -125.58,-8.90 -125.09,-9.68 -124.80,-10.68"/>
    </edge>
    <edge id=":A1n_w0" function="walkingarea">
        <lane id=":A1n_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-124.70,120.00 -126.70,120.00 -113.30,120.00 -115.30,120.00"/>
    </edge>
    <edge id=":A1s_w0" function="walkingarea">
        <lane id=":A1s_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-115.30,-120.00 -113.30,-120.00 -126.70,-120.00 -124.70,-120.00"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" allow="bicycle" speed="5.71" length="1.97" width="1.50" shape="56.05,11.90 55.80,9.94"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" allow="bicycle" speed="13.89" length="23.80" width="1.50" shape="56.05,11.90 56.05,-11.90"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" allow="bicycle" speed="10.15" length="13.26" width="1.50" shape="56.05,11.90 57.09,5.75 59.85,-0.45 60.00,-0.64"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" allow="bus" speed="7.13" length="5.99" width="3.20" shape="58.40,11.90 57.99,8.79 56.75,6.58 56.49,6.40"/>
        <lane id=":A2_3_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="8.33" width="3.20" shape="58.40,11.90 57.99,7.39 56.75,4.17 56.49,3.93"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.80" width="3.20" shape="58.40,11.90 58.40,-11.90"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="6.07" width="3.20" shape="58.40,11.90 59.24,7.44 59.93,6.08"/>
    </edge>
    <edge id=":A2_28" function="internal">
        <lane id=":A2_28_0" index="0" allow="bicycle" speed="5.71" length="5.29" width="1.50" shape="55.80,9.94 55.78,9.82 54.99,8.34 53.66,7.45 51.80,7.15"/>
    </edge>
    <edge id=":A2_29" function="internal">
        <lane id=":A2_29_0" index="0" allow="bicycle" speed="10.15" length="10.78" width="1.50" shape="60.00,-0.64 63.74,-5.23 68.20,-7.15"/>
    </edge>
    <edge id=":A2_30" function="internal">
        <lane id=":A2_30_0" index="0" allow="bus" speed="7.13" length="5.06" width="3.20" shape="56.49,6.40 54.69,5.24 51.80,4.80"/>
        <lane id=":A2_30_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="5.42" width="3.20" shape="56.49,3.93 54.69,2.24 51.80,1.60"/>
    </edge>
    <edge id=":A2_31" function="internal">
        <lane id=":A2_31_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="11.80" width="3.20" shape="59.93,6.08 61.46,3.06 64.60,-0.27 68.20,-1.60"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="68.20,7.15 66.34,7.45 65.66,7.90"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="68.20,7.15 51.80,7.15"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" allow="bicycle" speed="10.15" length="11.51" width="1.50" shape="68.20,7.15 63.74,5.23 59.85,0.45 59.65,-0.00"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" allow="bus" speed="13.89" length="16.40" width="3.20" shape="68.20,4.80 51.80,4.80"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="2.96" width="3.20" shape="68.20,1.60 65.31,2.24"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.40" width="3.20" shape="68.20,1.60 51.80,1.60"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="3.71" width="3.20" shape="68.20,1.60 64.72,0.31"/>
    </edge>
    <edge id=":A2_32" function="internal">
        <lane id=":A2_32_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="65.66,7.90 65.01,8.34 64.22,9.82 63.95,11.90"/>
    </edge>
    <edge id=":A2_33" function="internal">
        <lane id=":A2_33_0" index="0" allow="bicycle" speed="10.15" length="12.53" width="1.50" shape="59.65,-0.00 57.09,-5.75 56.05,-11.90"/>
    </edge>
    <edge id=":A2_34" function="internal">
        <lane id=":A2_34_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.80" width="3.20" shape="65.31,2.24 63.25,4.17 62.01,7.39 61.60,11.90"/>
    </edge>
    <edge id=":A2_35" function="internal">
        <lane id=":A2_35_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="14.15" width="3.20" shape="64.72,0.31 64.60,0.27 61.46,-3.06 59.24,-7.44 58.40,-11.90"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" allow="bicycle" speed="5.71" length="1.97" width="1.50" shape="63.95,-11.90 64.20,-9.94"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" allow="bicycle" speed="13.89" length="23.80" width="1.50" shape="63.95,-11.90 63.95,11.90"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" allow="bicycle" speed="10.15" length="13.26" width="1.50" shape="63.95,-11.90 62.91,-5.75 60.15,0.45 60.00,0.64"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" allow="bus" speed="7.13" length="5.99" width="3.20" shape="61.60,-11.90 62.01,-8.79 63.25,-6.57 63.51,-6.40"/>
        <lane id=":A2_17_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="8.33" width="3.20" shape="61.60,-11.90 62.01,-7.39 63.25,-4.17 63.51,-3.93"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" disallow="pedestrian" speed="13.89" length="23.80" width="3.20" shape="61.60,-11.90 61.60,11.90"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="6.07" width="3.20" shape="61.60,-11.90 60.76,-7.44 60.07,-6.08"/>
    </edge>
    <edge id=":A2_36" function="internal">
        <lane id=":A2_36_0" index="0" allow="bicycle" speed="5.71" length="5.29" width="1.50" shape="64.20,-9.94 64.22,-9.82 65.01,-8.34 66.34,-7.45 68.20,-7.15"/>
    </edge>
    <edge id=":A2_37" function="internal">
        <lane id=":A2_37_0" index="0" allow="bicycle" speed="10.15" length="10.78" width="1.50" shape="60.00,0.64 56.26,5.23 51.80,7.15"/>
    </edge>
    <edge id=":A2_38" function="internal">
        <lane id=":A2_38_0" index="0" allow="bus" speed="7.13" length="5.06" width="3.20" shape="63.51,-6.40 65.31,-5.24 68.20,-4.80"/>
        <lane id=":A2_38_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="5.42" width="3.20" shape="63.51,-3.93 65.31,-2.24 68.20,-1.60"/>
    </edge>
    <edge id=":A2_39" function="internal">
        <lane id=":A2_39_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="11.80" width="3.20" shape="60.07,-6.08 58.54,-3.06 55.40,0.27 51.80,1.60"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="51.80,-7.15 53.66,-7.45 54.34,-7.90"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="51.80,-7.15 68.20,-7.15"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" allow="bicycle" speed="10.15" length="11.51" width="1.50" shape="51.80,-7.15 56.26,-5.23 60.15,-0.45 60.35,0.00"/>
    </edge>
    <edge id=":A2_24" function="internal">
        <lane id=":A2_24_0" index="0" allow="bus" speed="13.89" length="16.40" width="3.20" shape="51.80,-4.80 68.20,-4.80"/>
    </edge>
    <edge id=":A2_25" function="internal">
        <lane id=":A2_25_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="2.96" width="3.20" shape="51.80,-1.60 54.69,-2.24"/>
    </edge>
    <edge id=":A2_26" function="internal">
        <lane id=":A2_26_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.40" width="3.20" shape="51.80,-1.60 68.20,-1.60"/>
    </edge>
    <edge id=":A2_27" function="internal">
        <lane id=":A2_27_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="3.71" width="3.20" shape="51.80,-1.60 55.28,-0.31"/>
    </edge>
    <edge id=":A2_40" function="internal">
        <lane id=":A2_40_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="54.34,-7.90 54.99,-8.34 55.78,-9.82 56.05,-11.90"/>
    </edge>
    <edge id=":A2_41" function="internal">
        <lane id=":A2_41_0" index="0" allow="bicycle" speed="10.15" length="12.53" width="1.50" shape="60.35,0.00 62.91,5.75 63.95,11.90"/>
    </edge>
    <edge id=":A2_42" function="internal">
        <lane id=":A2_42_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.80" width="3.20" shape="54.69,-2.24 56.75,-4.17 57.99,-7.39 58.40,-11.90"/>
    </edge>
    <edge id=":A2_43" function="internal">
        <lane id=":A2_43_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="14.15" width="3.20" shape="55.28,-0.31 55.40,-0.27 58.54,3.06 60.76,7.44 61.60,11.90"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2_A2n A2n_A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="64.70,9.90 55.30,9.90" outlineShape="64.80,11.90 55.30,11.90 55.20,10.68 54.91,9.68 54.42,8.90 53.74,8.34 53.21,8.14 55.30,7.90 64.70,7.90 66.79,8.14 66.26,8.34 65.58,8.90 65.09,9.68 64.80,10.68"/>
    </edge>
    <edge id=":A2_c1" function="crossing" crossingEdges="A2_A3 A3_A2">
        <lane id=":A2_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="66.20,-7.90 66.20,7.90" outlineShape="68.20,-8.00 68.20,8.00 67.13,8.01 66.26,8.34 65.58,8.90 65.09,9.68 64.96,10.12 64.20,7.90 64.20,-7.90 64.96,-10.12 65.09,-9.68 65.58,-8.90 66.26,-8.34 67.13,-8.01"/>
    </edge>
    <edge id=":A2_c2" function="crossing" crossingEdges="A2_A2s A2s_A2">
        <lane id=":A2_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="55.30,-9.90 64.70,-9.90" outlineShape="55.30,-11.90 64.80,-11.90 64.80,-10.68 65.09,-9.68 65.58,-8.90 66.26,-8.34 66.79,-8.14 64.70,-7.90 55.30,-7.90 53.21,-8.14 53.74,-8.34 54.42,-8.90 54.91,-9.68 55.20,-10.68"/>
    </edge>
    <edge id=":A2_c3" function="crossing" crossingEdges="A2_A1 A1_A2">
        <lane id=":A2_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="53.80,7.90 53.80,-7.90" outlineShape="51.80,8.00 51.80,-8.00 52.87,-8.01 53.74,-8.34 54.42,-8.90 54.91,-9.68 55.04,-10.12 55.80,-7.90 55.80,7.90 55.04,10.12 54.91,9.68 54.42,8.90 53.74,8.34 52.87,8.01"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="51.80,7.90 51.80,10.40 53.30,11.90 55.30,11.90 55.20,10.68 54.91,9.68 54.42,8.90 53.74,8.34 52.87,8.01"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="64.70,11.90 66.70,11.90 68.20,10.40 68.20,7.90 67.13,8.01 66.26,8.34 65.58,8.90 65.09,9.68 64.80,10.68"/>
    </edge>
    <edge id=":A2_w2" function="walkingarea">
        <lane id=":A2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="68.20,-7.90 68.20,-10.40 66.70,-11.90 64.70,-11.90 64.80,-10.68 65.09,-9.68 65.58,-8.90 66.26,-8.34 67.13,-8.01"/>
    </edge>
    <edge id=":A2_w3" function="walkingarea">
        <lane id=":A2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="55.30,-11.90 53.30,-11.90 51.80,-10.40 51.80,-7.90 52.87,-8.01 53.74,-8.34 54.42,-8.90 54.91,-9.68 55.20,-10.68"/>
    </edge>
    <edge id=":A2n_w0" function="walkingarea">
        <lane id=":A2n_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="55.30,120.00 53.30,120.00 66.70,120.00 64.70,120.00"/>
    </edge>
    <edge id=":A2s_w0" function="walkingarea">
        <lane id=":A2s_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="64.70,-120.00 66.70,-120.00 53.30,-120.00 55.30,-120.00"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" allow="bicycle" speed="5.71" length="7.26" width="1.50" shape="236.05,11.90 235.78,9.82 234.99,8.34 233.66,7.45 231.80,7.15"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" allow="bicycle" speed="13.89" length="23.80" width="1.50" shape="236.05,11.90 236.05,-11.90"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" allow="bicycle" speed="10.15" length="24.04" width="1.50" shape="236.05,11.90 237.09,5.75 239.85,-0.45 243.74,-5.23 248.20,-7.15"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" allow="bus" speed="7.13" length="11.05" width="3.20" shape="238.40,11.90 237.99,8.79 236.75,6.57 234.69,5.24 231.80,4.80"/>
        <lane id=":A3_3_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="13.76" width="3.20" shape="238.40,11.90 237.99,7.39 236.75,4.17 234.69,2.24 231.80,1.60"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.80" width="3.20" shape="238.40,11.90 238.40,-11.90"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="17.86" width="3.20" shape="238.40,11.90 239.24,7.44 241.46,3.06 244.60,-0.27 248.20,-1.60"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="248.20,7.15 246.34,7.45 245.66,7.90"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="248.20,7.15 231.80,7.15"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" allow="bicycle" speed="10.15" length="11.51" width="1.50" shape="248.20,7.15 243.74,5.23 239.85,0.45 239.65,0.00"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" allow="bus" speed="13.89" length="16.40" width="3.20" shape="248.20,4.80 231.80,4.80"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="2.96" width="3.20" shape="248.20,1.60 245.31,2.24"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.40" width="3.20" shape="248.20,1.60 231.80,1.60"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="3.71" width="3.20" shape="248.20,1.60 244.72,0.31"/>
    </edge>
    <edge id=":A3_28" function="internal">
        <lane id=":A3_28_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="245.66,7.90 245.01,8.34 244.22,9.82 243.95,11.90"/>
    </edge>
    <edge id=":A3_29" function="internal">
        <lane id=":A3_29_0" index="0" allow="bicycle" speed="10.15" length="12.53" width="1.50" shape="239.65,0.00 237.09,-5.75 236.05,-11.90"/>
    </edge>
    <edge id=":A3_30" function="internal">
        <lane id=":A3_30_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.80" width="3.20" shape="245.31,2.24 243.25,4.18 242.01,7.39 241.60,11.90"/>
    </edge>
    <edge id=":A3_31" function="internal">
        <lane id=":A3_31_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="14.15" width="3.20" shape="244.72,0.31 244.60,0.27 241.46,-3.06 239.24,-7.44 238.40,-11.90"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" allow="bicycle" speed="5.71" length="7.26" width="1.50" shape="243.95,-11.90 244.22,-9.82 245.01,-8.34 246.34,-7.45 248.20,-7.15"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" allow="bicycle" speed="13.89" length="23.80" width="1.50" shape="243.95,-11.90 243.95,11.90"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" allow="bicycle" speed="10.15" length="24.04" width="1.50" shape="243.95,-11.90 242.91,-5.75 240.15,0.45 236.26,5.23 231.80,7.15"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" allow="bus" speed="7.13" length="11.05" width="3.20" shape="241.60,-11.90 242.01,-8.79 243.25,-6.57 245.31,-5.24 248.20,-4.80"/>
        <lane id=":A3_17_1" index="1" disallow="pedestrian bicycle" speed="7.89" length="13.76" width="3.20" shape="241.60,-11.90 242.01,-7.39 243.25,-4.17 245.31,-2.24 248.20,-1.60"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" disallow="pedestrian" speed="13.89" length="23.80" width="3.20" shape="241.60,-11.90 241.60,11.90"/>
    </edge>
    <edge id=":A3_20" function="internal">
        <lane id=":A3_20_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="17.86" width="3.20" shape="241.60,-11.90 240.76,-7.44 238.54,-3.06 235.40,0.27 231.80,1.60"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" allow="bicycle" speed="5.71" length="2.70" width="1.50" shape="231.80,-7.15 233.66,-7.45 234.34,-7.90"/>
    </edge>
    <edge id=":A3_22" function="internal">
        <lane id=":A3_22_0" index="0" allow="bicycle" speed="13.89" length="16.40" width="1.50" shape="231.80,-7.15 248.20,-7.15"/>
    </edge>
    <edge id=":A3_23" function="internal">
        <lane id=":A3_23_0" index="0" allow="bicycle" speed="10.15" length="11.51" width="1.50" shape="231.80,-7.15 236.26,-5.23 240.15,-0.45 240.35,-0.00"/>
    </edge>
    <edge id=":A3_24" function="internal">
        <lane id=":A3_24_0" index="0" allow="bus" speed="13.89" length="16.40" width="3.20" shape="231.80,-4.80 248.20,-4.80"/>
    </edge>
    <edge id=":A3_25" function="internal">
        <lane id=":A3_25_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="2.96" width="3.20" shape="231.80,-1.60 234.69,-2.24"/>
    </edge>
    <edge id=":A3_26" function="internal">
        <lane id=":A3_26_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="16.40" width="3.20" shape="231.80,-1.60 248.20,-1.60"/>
    </edge>
    <edge id=":A3_27" function="internal">
        <lane id=":A3_27_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="3.71" width="3.20" shape="231.80,-1.60 235.28,-0.31"/>
    </edge>
    <edge id=":A3_32" function="internal">
        <lane id=":A3_32_0" index="0" allow="bicycle" speed="5.71" length="4.57" width="1.50" shape="234.34,-7.90 234.99,-8.34 235.78,-9.82 236.05,-11.90"/>
    </edge>
    <edge id=":A3_33" function="internal">
        <lane id=":A3_33_0" index="0" allow="bicycle" speed="10.15" length="12.53" width="1.50" shape="240.35,-0.00 242.91,5.75 243.95,11.90"/>
    </edge>
    <edge id=":A3_34" function="internal">
        <lane id=":A3_34_0" index="0" disallow="pedestrian bicycle" speed="7.89" length="10.80" width="3.20" shape="234.69,-2.24 236.75,-4.18 237.99,-7.39 238.40,-11.90"/>
    </edge>
    <edge id=":A3_35" function="internal">
        <lane id=":A3_35_0" index="0" disallow="pedestrian bicycle" speed="8.91" length="14.15" width="3.20" shape="235.28,-0.31 235.40,-0.27 238.54,3.06 240.76,7.44 241.60,11.90"/>
    </edge>
    <edge id=":A3_c0" function="crossing" crossingEdges="A3_A3n A3n_A3">
        <lane id=":A3_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="244.70,9.90 235.30,9.90" outlineShape="244.80,11.90 235.20,11.90 231.80,7.90 231.80,10.40 233.30,11.90 235.30,11.90 231.80,7.90 248.20,7.90 247.13,8.01 246.26,8.34 245.57,8.90 245.09,9.68 244.80,10.68"/>
    </edge>
    <edge id=":A3_c1" function="crossing" crossingEdges="A3_A4 A4_A3">
        <lane id=":A3_c1_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="246.20,-7.90 246.20,7.90" outlineShape="248.20,-8.00 248.20,8.00 247.13,8.01 246.26,8.34 245.57,8.90 245.09,9.68 244.96,10.12 244.20,7.90 244.20,-7.90 244.96,-10.12 245.09,-9.68 245.57,-8.90 246.26,-8.34 247.13,-8.01"/>
    </edge>
    <edge id=":A3_c2" function="crossing" crossingEdges="A3_A3s A3s_A3">
        <lane id=":A3_c2_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="235.30,-9.90 244.70,-9.90" outlineShape="235.20,-11.90 244.80,-11.90 248.20,-7.90 248.20,-10.40 246.70,-11.90 244.70,-11.90 248.20,-7.90 231.80,-7.90 232.87,-8.01 233.74,-8.34 234.43,-8.90 234.91,-9.68 235.20,-10.68"/>
    </edge>
    <edge id=":A3_c3" function="crossing" crossingEdges="A3_A2 A2_A3">
        <lane id=":A3_c3_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="4.00" shape="233.80,7.90 233.80,-7.90" outlineShape="231.80,8.00 231.80,-8.00 232.87,-8.01 233.74,-8.34 234.43,-8.90 234.91,-9.68 235.04,-10.12 235.80,-7.90 235.80,7.90 235.04,10.12 234.91,9.68 234.43,8.90 233.74,8.34 232.87,8.01"/>
    </edge>
    <edge id=":A3_w0" function="walkingarea">
        <lane id=":A3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="231.80,7.90 231.80,10.40 233.30,11.90 235.30,11.90 235.20,10.68 234.91,9.68 234.43,8.90 233.74,8.34 232.87,8.01"/>
    </edge>
    <edge id=":A3_w1" function="walkingarea">
        <lane id=":A3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="244.70,11.90 246.70,11.90 248.20,10.40 248.20,7.90 247.13,8.01 246.26,8.34 245.57,8.90 245.09,9.68 244.80,10.68"/>
    </edge>
    <edge id=":A3_w2" function="walkingarea">
        <lane id=":A3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="248.20,-7.90 248.20,-10.40 246.70,-11.90 244.70,-11.90 244.80,-10.68 245.09,-9.68 245.57,-8.90 246.26,-8.34 247.13,-8.01"/>
    </edge>
    <edge id=":A3_w3" function="walkingarea">
        <lane id=":A3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="235.30,-11.90 233.30,-11.90 231.80,-10.40 231.80,-7.90 232.87,-8.01 233.74,-8.34 234.43,-8.90 234.91,-9.68 235.20,-10.68"/>
    </edge>
    <edge id=":A3n_w0" function="walkingarea">
        <lane id=":A3n_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="235.30,120.00 233.30,120.00 246.70,120.00 244.70,120.00"/>
    </edge>
    <edge id=":A3s_w0" function="walkingarea">
        <lane id=":A3s_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="244.70,-120.00 246.70,-120.00 233.30,-120.00 235.30,-120.00"/>
    </edge>
    <edge id=":A4_w0" function="walkingarea">
        <lane id=":A4_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.30" width="2.50" shape="420.00,7.90 420.00,10.40 420.00,-10.40 420.00,-7.90"/>
    </edge>

    <edge id="A0_A1" from="A0" to="A1" priority="2">
        <lane id="A0_A1_0" index="0" allow="pedestrian" speed="13.89" length="171.80" width="2.50" shape="-300.00,-9.15 -128.20,-9.15"/>
        <lane id="A0_A1_1" index="1" allow="bicycle" speed="13.89" length="171.80" width="1.50" shape="-300.00,-7.15 -128.20,-7.15"/>
        <lane id="A0_A1_2" index="2" allow="bus" speed="13.89" length="171.80" width="3.20" shape="-300.00,-4.80 -128.20,-4.80"/>
        <lane id="A0_A1_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="171.80" width="3.20" shape="-300.00,-1.60 -128.20,-1.60"/>
    </edge>
    <edge id="A1_A0" from="A1" to="A0" priority="2">
        <lane id="A1_A0_0" index="0" allow="pedestrian" speed="13.89" length="171.80" width="2.50" shape="-128.20,9.15 -300.00,9.15"/>
        <lane id="A1_A0_1" index="1" allow="bicycle" speed="13.89" length="171.80" width="1.50" shape="-128.20,7.15 -300.00,7.15"/>
        <lane id="A1_A0_2" index="2" allow="bus" speed="13.89" length="171.80" width="3.20" shape="-128.20,4.80 -300.00,4.80"/>
        <lane id="A1_A0_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="171.80" width="3.20" shape="-128.20,1.60 -300.00,1.60"/>
    </edge>
    <edge id="A1_A1n" from="A1" to="A1n" priority="1">
        <lane id="A1_A1n_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="-114.30,11.90 -114.30,120.00"/>
        <lane id="A1_A1n_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="-116.05,11.90 -116.05,120.00"/>
        <lane id="A1_A1n_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="-118.40,11.90 -118.40,120.00"/>
    </edge>
    <edge id="A1_A1s" from="A1" to="A1s" priority="1">
        <lane id="A1_A1s_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="-125.70,-11.90 -125.70,-120.00"/>
        <lane id="A1_A1s_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="-123.95,-11.90 -123.95,-120.00"/>
        <lane id="A1_A1s_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="-121.60,-11.90 -121.60,-120.00"/>
    </edge>
    <edge id="A1_A2" from="A1" to="A2" priority="2">
        <lane id="A1_A2_0" index="0" allow="pedestrian" speed="13.89" length="163.60" width="2.50" shape="-111.80,-9.15 51.80,-9.15"/>
        <lane id="A1_A2_1" index="1" allow="bicycle" speed="13.89" length="163.60" width="1.50" shape="-111.80,-7.15 51.80,-7.15"/>
        <lane id="A1_A2_2" index="2" allow="bus" speed="13.89" length="163.60" width="3.20" shape="-111.80,-4.80 51.80,-4.80"/>
        <lane id="A1_A2_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="163.60" width="3.20" shape="-111.80,-1.60 51.80,-1.60"/>
    </edge>
    <edge id="A1n_A1" from="A1n" to="A1" priority="1">
        <lane id="A1n_A1_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="-125.70,120.00 -125.70,11.90"/>
        <lane id="A1n_A1_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="-123.95,120.00 -123.95,11.90"/>
        <lane id="A1n_A1_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="-121.60,120.00 -121.60,11.90"/>
    </edge>
    <edge id="A1s_A1" from="A1s" to="A1" priority="1">
        <lane id="A1s_A1_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="-114.30,-120.00 -114.30,-11.90"/>
        <lane id="A1s_A1_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="-116.05,-120.00 -116.05,-11.90"/>
        <lane id="A1s_A1_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="-118.40,-120.00 -118.40,-11.90"/>
    </edge>
    <edge id="A2_A1" from="A2" to="A1" priority="2">
        <lane id="A2_A1_0" index="0" allow="pedestrian" speed="13.89" length="163.60" width="2.50" shape="51.80,9.15 -111.80,9.15"/>
        <lane id="A2_A1_1" index="1" allow="bicycle" speed="13.89" length="163.60" width="1.50" shape="51.80,7.15 -111.80,7.15"/>
        <lane id="A2_A1_2" index="2" allow="bus" speed="13.89" length="163.60" width="3.20" shape="51.80,4.80 -111.80,4.80"/>
        <lane id="A2_A1_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="163.60" width="3.20" shape="51.80,1.60 -111.80,1.60"/>
    </edge>
    <edge id="A2_A2n" from="A2" to="A2n" priority="1">
        <lane id="A2_A2n_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="65.70,11.90 65.70,120.00"/>
        <lane id="A2_A2n_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="63.95,11.90 63.95,120.00"/>
        <lane id="A2_A2n_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="61.60,11.90 61.60,120.00"/>
    </edge>
    <edge id="A2_A2s" from="A2" to="A2s" priority="1">
        <lane id="A2_A2s_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="54.30,-11.90 54.30,-120.00"/>
        <lane id="A2_A2s_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="56.05,-11.90 56.05,-120.00"/>
        <lane id="A2_A2s_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="58.40,-11.90 58.40,-120.00"/>
    </edge>
    <edge id="A2_A3" from="A2" to="A3" priority="2">
        <lane id="A2_A3_0" index="0" allow="pedestrian" speed="13.89" length="163.60" width="2.50" shape="68.20,-9.15 231.80,-9.15"/>
        <lane id="A2_A3_1" index="1" allow="bicycle" speed="13.89" length="163.60" width="1.50" shape="68.20,-7.15 231.80,-7.15"/>
        <lane id="A2_A3_2" index="2" allow="bus" speed="13.89" length="163.60" width="3.20" shape="68.20,-4.80 231.80,-4.80"/>
        <lane id="A2_A3_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="163.60" width="3.20" shape="68.20,-1.60 231.80,-1.60"/>
    </edge>
    <edge id="A2n_A2" from="A2n" to="A2" priority="1">
        <lane id="A2n_A2_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="54.30,120.00 54.30,11.90"/>
        <lane id="A2n_A2_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="56.05,120.00 56.05,11.90"/>
        <lane id="A2n_A2_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="58.40,120.00 58.40,11.90"/>
    </edge>
    <edge id="A2s_A2" from="A2s" to="A2" priority="1">
        <lane id="A2s_A2_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="65.70,-120.00 65.70,-11.90"/>
        <lane id="A2s_A2_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="63.95,-120.00 63.95,-11.90"/>
        <lane id="A2s_A2_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="61.60,-120.00 61.60,-11.90"/>
    </edge>
    <edge id="A3_A2" from="A3" to="A2" priority="2">
        <lane id="A3_A2_0" index="0" allow="pedestrian" speed="13.89" length="163.60" width="2.50" shape="231.80,9.15 68.20,9.15"/>
        <lane id="A3_A2_1" index="1" allow="bicycle" speed="13.89" length="163.60" width="1.50" shape="231.80,7.15 68.20,7.15"/>
        <lane id="A3_A2_2" index="2" allow="bus" speed="13.89" length="163.60" width="3.20" shape="231.80,4.80 68.20,4.80"/>
        <lane id="A3_A2_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="163.60" width="3.20" shape="231.80,1.60 68.20,1.60"/>
    </edge>
    <edge id="A3_A3n" from="A3" to="A3n" priority="1">
        <lane id="A3_A3n_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="245.70,11.90 245.70,120.00"/>
        <lane id="A3_A3n_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="243.95,11.90 243.95,120.00"/>
        <lane id="A3_A3n_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="241.60,11.90 241.60,120.00"/>
    </edge>
    <edge id="A3_A3s" from="A3" to="A3s" priority="1">
        <lane id="A3_A3s_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="234.30,-11.90 234.30,-120.00"/>
        <lane id="A3_A3s_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="236.05,-11.90 236.05,-120.00"/>
        <lane id="A3_A3s_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="238.40,-11.90 238.40,-120.00"/>
    </edge>
    <edge id="A3_A4" from="A3" to="A4" priority="2">
        <lane id="A3_A4_0" index="0" allow="pedestrian" speed="13.89" length="171.80" width="2.50" shape="248.20,-9.15 420.00,-9.15"/>
        <lane id="A3_A4_1" index="1" allow="bicycle" speed="13.89" length="171.80" width="1.50" shape="248.20,-7.15 420.00,-7.15"/>
        <lane id="A3_A4_2" index="2" allow="bus" speed="13.89" length="171.80" width="3.20" shape="248.20,-4.80 420.00,-4.80"/>
        <lane id="A3_A4_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="171.80" width="3.20" shape="248.20,-1.60 420.00,-1.60"/>
    </edge>
    <edge id="A3n_A3" from="A3n" to="A3" priority="1">
        <lane id="A3n_A3_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="234.30,120.00 234.30,11.90"/>
        <lane id="A3n_A3_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="236.05,120.00 236.05,11.90"/>
        <lane id="A3n_A3_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="238.40,120.00 238.40,11.90"/>
    </edge>
    <edge id="A3s_A3" from="A3s" to="A3" priority="1">
        <lane id="A3s_A3_0" index="0" allow="pedestrian" speed="13.89" length="108.10" width="2.00" shape="245.70,-120.00 245.70,-11.90"/>
        <lane id="A3s_A3_1" index="1" allow="bicycle" speed="13.89" length="108.10" width="1.50" shape="243.95,-120.00 243.95,-11.90"/>
        <lane id="A3s_A3_2" index="2" disallow="pedestrian" speed="13.89" length="108.10" width="3.20" shape="241.60,-120.00 241.60,-11.90"/>
    </edge>
    <edge id="A4_A3" from="A4" to="A3" priority="2">
        <lane id="A4_A3_0" index="0" allow="pedestrian" speed="13.89" length="171.80" width="2.50" shape="420.00,9.15 248.20,9.15"/>
        <lane id="A4_A3_1" index="1" allow="bicycle" speed="13.89" length="171.80" width="1.50" shape="420.00,7.15 248.20,7.15"/>
        <lane id="A4_A3_2" index="2" allow="bus" speed="13.89" length="171.80" width="3.20" shape="420.00,4.80 248.20,4.80"/>
        <lane id="A4_A3_3" index="3" disallow="pedestrian bicycle" speed="13.89" length="171.80" width="3.20" shape="420.00,1.60 248.20,1.60"/>
    </edge>

    <tlLogic id="A2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrrrrgGgGgGgrrrrrrrgGgGgGgGrGr"/>
        <phase duration="5"  state="rrrrrrrgGgGgGgrrrrrrrgGgGgGgrrrr"/>
        <phase duration="3"  state="rrrrrrryyyyyyyrrrrrrryyyyyyyrrrr"/>
        <phase duration="37" state="gGgggGgrrrrrrrgGgggGgrrrrrrrrGrG"/>
        <phase duration="5"  state="gGgggGgrrrrrrrgGgggGgrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyyyrrrrrrryyyyyyyrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="A0" type="dead_end" x="-300.00" y="0.00" incLanes="A1_A0_0 A1_A0_1 A1_A0_2 A1_A0_3" intLanes="" shape="-300.00,0.00 -300.00,10.40 -300.00,0.00"/>
    <junction id="A1" type="priority" x="-120.00" y="0.00" incLanes="A1n_A1_0 A1n_A1_1 A1n_A1_2 A2_A1_0 A2_A1_1 A2_A1_2 A2_A1_3 A1s_A1_0 A1s_A1_1 A1s_A1_2 A0_A1_0 A0_A1_1 A0_A1_2 A0_A1_3 :A1_w1_0 :A1_w2_0 :A1_w3_0 :A1_w0_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_3_1 :A1_5_0 :A1_6_0 :A1_28_0 :A1_8_0 :A1_29_0 :A1_10_0 :A1_30_0 :A1_12_0 :A1_31_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_17_1 :A1_19_0 :A1_20_0 :A1_32_0 :A1_22_0 :A1_33_0 :A1_24_0 :A1_34_0 :A1_26_0 :A1_35_0 :A1_c0_0 :A1_c1_0 :A1_c2_0 :A1_c3_0" shape="-126.70,11.90 -113.30,11.90 -113.13,11.07 -112.92,10.77 -112.63,10.57 -112.26,10.44 -111.80,10.40 -111.80,-10.40 -112.63,-10.57 -112.92,-10.78 -113.13,-11.07 -113.26,-11.44 -113.30,-11.90 -126.70,-11.90 -126.87,-11.07 -127.08,-10.77 -127.37,-10.57 -127.74,-10.44 -128.20,-10.40 -128.20,10.40 -127.37,10.57 -127.08,10.78 -126.87,11.07 -126.74,11.44">
        <request index="0"  response="10000000000000000000000100000000" foes="10010000000000010000000100000000" cont="0"/>
        <request index="1"  response="00001111111000000001011100000000" foes="01011111111100010001011100011000" cont="0"/>
        <request index="2"  response="00101101110011111111011100100000" foes="00111101110011111111011100111000" cont="0"/>
        <request index="3"  response="10000000000000000000010100000110" foes="10010000000000010000010100000110" cont="0"/>
        <request index="4"  response="10000000000000000001010100000110" foes="10010000000100010001010100000110" cont="0"/>
        <request index="5"  response="00001111110000000011011100000000" foes="01011111110100010011011100000100" cont="0"/>
        <request index="6"  response="00101101100011101011011100000000" foes="00111101100011101011011100000000" cont="0"/>
        <request index="7"  response="00010000000000000000000000000000" foes="00110000100000001000000000000000" cont="1"/>
        <request index="8"  response="00000000000000000000000000000000" foes="10101000100010011000100001111111" cont="0"/>
        <request index="9"  response="01000111011000000001010000000000" foes="01100111111110011001110001100110" cont="1"/>
        <request index="10" response="00000000000000000000000000000000" foes="10101000100010011000101001111110" cont="0"/>
        <request index="11" response="00010000000000000000011100000000" foes="00111000100010001000011100000000" cont="1"/>
        <request index="12" response="00000000000000000000000000000000" foes="10101000100110011000001001111110" cont="0"/>
        <request index="13" response="01000111010000000000000000000000" foes="01100111010110011000000001100100" cont="1"/>
        <request index="14" response="00100000010000000000000000000000" foes="01100000010000000000000000000100" cont="0"/>
        <request index="15" response="00000101110000000011111110000000" foes="01010101110001100011111111000100" cont="0"/>
        <request index="16" response="10001101110010000011011100111011" foes="11001101110011100011011100111111" cont="0"/>
        <request index="17" response="00100001010000011000000000000000" foes="01100001010000011000000000000100" cont="0"/>
        <request index="18" response="00100101010000011000000000000000" foes="01100101010000011000000001000100" cont="0"/>
        <request index="19" response="00001101110000000011111100000000" foes="01011101110000010011111101000100" cont="0"/>
        <request index="20" response="10001101110000000011011000111010" foes="11001101110000000011011000111010" cont="0"/>
        <request index="21" response="01000000000000000000000000000000" foes="11000000000000000000001000000010" cont="1"/>
        <request index="22" response="00000000000000000000000000000000" foes="10100010000111111110001000100110" cont="0"/>
        <request index="23" response="00010101000000000001111110000000" foes="10010111000110011001111111100110" cont="1"/>
        <request index="24" response="00000000000000000000000000000000" foes="10100010100111111010001000100110" cont="0"/>
        <request index="25" response="01000001110000000000000000000000" foes="11000001110000000010001000100010" cont="1"/>
        <request index="26" response="00000000000000000000000000000000" foes="10100000100111111010001001100110" cont="0"/>
        <request index="27" response="00010000000000000001110100000000" foes="10010000000110010001110101100110" cont="1"/>
        <request index="28" response="00000000000010001000000001111111" foes="00001000100010001000100011111111" cont="0"/>
        <request index="29" response="00000101010000000011111110000000" foes="00000101010001100111111111000100" cont="0"/>
        <request index="30" response="00000000000111111100000000100010" foes="00000010001111111110001000100010" cont="0"/>
        <request index="31" response="00001111111000000001010100000000" foes="00001111111100010001010100011001" cont="0"/>
    </junction>
    <junction id="A1n" type="dead_end" x="-120.00" y="120.00" incLanes="A1_A1n_0 A1_A1n_1 A1_A1n_2" intLanes="" shape="-120.00,120.00 -113.30,120.00 -120.00,120.00"/>
    <junction id="A1s" type="dead_end" x="-120.00" y="-120.00" incLanes="A1_A1s_0 A1_A1s_1 A1_A1s_2" intLanes="" shape="-120.00,-120.00 -126.70,-120.00 -120.00,-120.00"/>
    <junction id="A2" type="traffic_light" x="60.00" y="0.00" incLanes="A2n_A2_0 A2n_A2_1 A2n_A2_2 A3_A2_0 A3_A2_1 A3_A2_2 A3_A2_3 A2s_A2_0 A2s_A2_1 A2s_A2_2 A1_A2_0 A1_A2_1 A1_A2_2 A1_A2_3 :A2_w1_0 :A2_w2_0 :A2_w3_0 :A2_w0_0" intLanes=":A2_28_0 :A2_1_0 :A2_29_0 :A2_30_0 :A2_30_1 :A2_5_0 :A2_31_0 :A2_32_0 :A2_8_0 :A2_33_0 :A2_10_0 :A2_34_0 :A2_12_0 :A2_35_0 :A2_36_0 :A2_15_0 :A2_37_0 :A2_38_0 :A2_38_1 :A2_19_0 :A2_39_0 :A2_40_0 :A2_22_0 :A2_41_0 :A2_24_0 :A2_42_0 :A2_26_0 :A2_43_0 :A2_c0_0 :A2_c1_0 :A2_c2_0 :A2_c3_0" shape="53.30,11.90 66.70,11.90 66.87,11.07 67.08,10.77 67.37,10.57 67.74,10.44 68.20,10.40 68.20,-10.40 67.37,-10.57 67.08,-10.78 66.87,-11.07 66.74,-11.44 66.70,-11.90 53.30,-11.90 53.13,-11.07 52.92,-10.77 52.63,-10.57 52.26,-10.44 51.80,-10.40 51.80,10.40 52.63,10.57 52.92,10.78 53.13,11.07 53.26,11.44">
        <request index="0"  response="10010000000000000000000100000000" foes="10010000000000010000000100000000" cont="1"/>
        <request index="1"  response="01011111111000000001011100000000" foes="01011111111100010001011100011000" cont="0"/>
        <request index="2"  response="00111101110011111111011100100000" foes="00111101110011111111011100111000" cont="1"/>
        <request index="3"  response="10010000000000000000010100000110" foes="10010000000000010000010100000110" cont="1"/>
        <request index="4"  response="10010000000000000001010100000110" foes="10010000000100010001010100000110" cont="1"/>
        <request index="5"  response="01011111110000000011011100000000" foes="01011111110100010011011100000100" cont="0"/>
        <request index="6"  response="00111101100011101011011100000000" foes="00111101100011101011011100000000" cont="1"/>
        <request index="7"  response="00110000000000000000000000000000" foes="00110000100000001000000000000000" cont="1"/>
        <request index="8"  response="10100000000000010000000001011101" foes="10101000100010011000100001111111" cont="0"/>
        <request index="9"  response="01100111011100010001010001000100" foes="01100111111110011001110001100110" cont="1"/>
        <request index="10" response="10100000000000010000000001011100" foes="10101000100010011000101001111110" cont="0"/>
        <request index="11" response="00110000000000000000011100000000" foes="00111000100010001000011100000000" cont="1"/>
        <request index="12" response="10100000000100010000000001010100" foes="10101000100110011000001001111110" cont="0"/>
        <request index="13" response="01100111010100010000000001000100" foes="01100111010110011000000001100100" cont="1"/>
        <request index="14" response="01100000010000000000000000000000" foes="01100000010000000000000000000100" cont="1"/>
        <request index="15" response="01010101110000000011111110000000" foes="01010101110001100011111111000100" cont="0"/>
        <request index="16" response="11001101110010000011011100111011" foes="11001101110011100011011100111111" cont="1"/>
        <request index="17" response="01100001010000011000000000000000" foes="01100001010000011000000000000100" cont="1"/>
        <request index="18" response="01100101010000011000000000000000" foes="01100101010000011000000001000100" cont="1"/>
        <request index="19" response="01011101110000000011111100000000" foes="01011101110000010011111101000100" cont="0"/>
        <request index="20" response="11001101110000000011011000111010" foes="11001101110000000011011000111010" cont="1"/>
        <request index="21" response="11000000000000000000000000000000" foes="11000000000000000000001000000010" cont="1"/>
        <request index="22" response="10100000000101110100000000000100" foes="10100010000111111110001000100110" cont="0"/>
        <request index="23" response="10010101000100010001111111000100" foes="10010111000110011001111111100110" cont="1"/>
        <request index="24" response="10100000000101110000000000000100" foes="10100010100111111010001000100110" cont="0"/>
        <request index="25" response="11000001110000000000000000000000" foes="11000001110000000010001000100010" cont="1"/>
        <request index="26" response="10100000000101010000000001000100" foes="10100000100111111010001001100110" cont="0"/>
        <request index="27" response="10010000000100010001110101000100" foes="10010000000110010001110101100110" cont="1"/>
        <request index="28" response="00000000000000000000000000000000" foes="00001000100010001000100011111111" cont="0"/>
        <request index="29" response="00000000000000000000000000000000" foes="00000101010001100111111111000100" cont="0"/>
        <request index="30" response="00000000000000000000000000000000" foes="00000010001111111110001000100010" cont="0"/>
        <request index="31" response="00000000000000000000000000000000" foes="00001111111100010001010100011001" cont="0"/>
    </junction>
    <junction id="A2n" type="dead_end" x="60.00" y="120.00" incLanes="A2_A2n_0 A2_A2n_1 A2_A2n_2" intLanes="" shape="60.00,120.00 66.70,120.00 60.00,120.00"/>
    <junction id="A2s" type="dead_end" x="60.00" y="-120.00" incLanes="A2_A2s_0 A2_A2s_1 A2_A2s_2" intLanes="" shape="60.00,-120.00 53.30,-120.00 60.00,-120.00"/>
    <junction id="A3" type="priority" x="240.00" y="0.00" incLanes="A3n_A3_0 A3n_A3_1 A3n_A3_2 A4_A3_0 A4_A3_1 A4_A3_2 A4_A3_3 A3s_A3_0 A3s_A3_1 A3s_A3_2 A2_A3_0 A2_A3_1 A2_A3_2 A2_A3_3 :A3_w1_0 :A3_w2_0 :A3_w3_0 :A3_w0_0" intLanes=":A3_0_0 :A3_1_0 :A3_2_0 :A3_3_0 :A3_3_1 :A3_5_0 :A3_6_0 :A3_28_0 :A3_8_0 :A3_29_0 :A3_10_0 :A3_30_0 :A3_12_0 :A3_31_0 :A3_14_0 :A3_15_0 :A3_16_0 :A3_17_0 :A3_17_1 :A3_19_0 :A3_20_0 :A3_32_0 :A3_22_0 :A3_33_0 :A3_24_0 :A3_34_0 :A3_26_0 :A3_35_0 :A3_c0_0 :A3_c1_0 :A3_c2_0 :A3_c3_0" shape="233.30,11.90 246.70,11.90 246.87,11.07 247.07,10.78 247.37,10.57 247.74,10.44 248.20,10.40 248.20,-10.40 247.37,-10.57 247.07,-10.78 246.87,-11.07 246.74,-11.44 246.70,-11.90 233.30,-11.90 233.13,-11.07 232.93,-10.78 232.63,-10.57 232.26,-10.44 231.80,-10.40 231.80,10.40 232.63,10.57 232.93,10.78 233.13,11.07 233.26,11.44">
        <request index="0"  response="10000000000000000000000100000000" foes="10010000000000010000000100000000" cont="0"/>
        <request index="1"  response="00001111111000000001011100000000" foes="01011111111100010001011100011000" cont="0"/>
        <request index="2"  response="00101101110011111111011100100000" foes="00111101110011111111011100111000" cont="0"/>
        <request index="3"  response="10000000000000000000010100000110" foes="10010000000000010000010100000110" cont="0"/>
        <request index="4"  response="10000000000000000001010100000110" foes="10010000000100010001010100000110" cont="0"/>
        <request index="5"  response="00001111110000000011011100000000" foes="01011111110100010011011100000100" cont="0"/>
        <request index="6"  response="00101101100011101011011100000000" foes="00111101100011101011011100000000" cont="0"/>
        <request index="7"  response="00010000000000000000000000000000" foes="00110000100000001000000000000000" cont="1"/>
        <request index="8"  response="00000000000000000000000000000000" foes="10101000100010011000100001111111" cont="0"/>
        <request index="9"  response="01000111011000000001010000000000" foes="01100111111110011001110001100110" cont="1"/>
        <request index="10" response="00000000000000000000000000000000" foes="10101000100010011000101001111110" cont="0"/>
        <request index="11" response="00010000000000000000011100000000" foes="00111000100010001000011100000000" cont="1"/>
        <request index="12" response="00000000000000000000000000000000" foes="10101000100110011000001001111110" cont="0"/>
        <request index="13" response="01000111010000000000000000000000" foes="01100111010110011000000001100100" cont="1"/>
        <request index="14" response="00100000010000000000000000000000" foes="01100000010000000000000000000100" cont="0"/>
        <request index="15" response="00000101110000000011111110000000" foes="01010101110001100011111111000100" cont="0"/>
        <request index="16" response="10001101110010000011011100111011" foes="11001101110011100011011100111111" cont="0"/>
        <request index="17" response="00100001010000011000000000000000" foes="01100001010000011000000000000100" cont="0"/>
        <request index="18" response="00100101010000011000000000000000" foes="01100101010000011000000001000100" cont="0"/>
        <request index="19" response="00001101110000000011111100000000" foes="01011101110000010011111101000100" cont="0"/>
        <request index="20" response="10001101110000000011011000111010" foes="11001101110000000011011000111010" cont="0"/>
        <request index="21" response="01000000000000000000000000000000" foes="11000000000000000000001000000010" cont="1"/>
        <request index="22" response="00000000000000000000000000000000" foes="10100010000111111110001000100110" cont="0"/>
        <request index="23" response="00010101000000000001111110000000" foes="10010111000110011001111111100110" cont="1"/>
        <request index="24" response="00000000000000000000000000000000" foes="10100010100111111010001000100110" cont="0"/>
        <request index="25" response="01000001110000000000000000000000" foes="11000001110000000010001000100010" cont="1"/>
        <request index="26" response="00000000000000000000000000000000" foes="10100000100111111010001001100110" cont="0"/>
        <request index="27" response="00010000000000000001110100000000" foes="10010000000110010001110101100110" cont="1"/>
        <request index="28" response="00000000000010001000000001111111" foes="00001000100010001000100011111111" cont="0"/>
        <request index="29" response="00000101010000000011111110000000" foes="00000101010001100111111111000100" cont="0"/>
        <request index="30" response="00000000000111111100000000100010" foes="00000010001111111110001000100010" cont="0"/>
        <request index="31" response="00001111111000000001010100000000" foes="00001111111100010001010100011001" cont="0"/>
    </junction>
    <junction id="A3n" type="dead_end" x="240.00" y="120.00" incLanes="A3_A3n_0 A3_A3n_1 A3_A3n_2" intLanes="" shape="240.00,120.00 246.70,120.00 240.00,120.00"/>
    <junction id="A3s" type="dead_end" x="240.00" y="-120.00" incLanes="A3_A3s_0 A3_A3s_1 A3_A3s_2" intLanes="" shape="240.00,-120.00 233.30,-120.00 240.00,-120.00"/>
    <junction id="A4" type="dead_end" x="420.00" y="0.00" incLanes="A3_A4_0 A3_A4_1 A3_A4_2 A3_A4_3" intLanes="" shape="420.00,0.00 420.00,-10.40 420.00,0.00"/>

    <junction id=":A1_28_0" type="internal" x="-114.34" y="7.90" incLanes=":A1_7_0" intLanes=":A1_15_0 :A1_19_0 :A1_23_0 :A1_27_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_29_0" type="internal" x="-120.35" y="-0.00" incLanes=":A1_9_0 A0_A1_1 A0_A1_2 A0_A1_3" intLanes=":A1_1_0 :A1_2_0 :A1_5_0 :A1_6_0 :A1_10_0 :A1_12_0 :A1_15_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_30_0" type="internal" x="-114.69" y="2.24" incLanes=":A1_11_0 A2_A1_1 A2_A1_2" intLanes=":A1_8_0 :A1_9_0 :A1_10_0 :A1_15_0 :A1_19_0 :A1_23_0 :A1_27_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_31_0" type="internal" x="-115.28" y="0.31" incLanes=":A1_13_0 A0_A1_1 A0_A1_2 A0_A1_3" intLanes=":A1_1_0 :A1_2_0 :A1_5_0 :A1_6_0 :A1_15_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_25_0 :A1_26_0 :A1_c1_0 :A1_c2_0"/>
    <junction id=":A1_32_0" type="internal" x="-125.66" y="-7.90" incLanes=":A1_21_0" intLanes=":A1_1_0 :A1_5_0 :A1_9_0 :A1_13_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_33_0" type="internal" x="-119.65" y="0.00" incLanes=":A1_23_0 :A1_9_0 A2_A1_1 A2_A1_2 A2_A1_3" intLanes=":A1_29_0 :A1_1_0 :A1_2_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_15_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_24_0 :A1_26_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A1_34_0" type="internal" x="-125.31" y="-2.24" incLanes=":A1_25_0 A0_A1_1 A0_A1_2" intLanes=":A1_1_0 :A1_5_0 :A1_9_0 :A1_13_0 :A1_22_0 :A1_23_0 :A1_24_0 :A1_c2_0 :A1_c3_0"/>
    <junction id=":A1_35_0" type="internal" x="-124.72" y="-0.31" incLanes=":A1_27_0 :A1_9_0 A2_A1_1 A2_A1_2 A2_A1_3" intLanes=":A1_29_0 :A1_1_0 :A1_2_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_15_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_c0_0 :A1_c3_0"/>
    <junction id=":A2_28_0" type="internal" x="55.80" y="9.94" incLanes=":A2_0_0" intLanes=":A2_8_0 :A2_10_0 :A2_12_0 :A2_16_0 :A2_20_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_29_0" type="internal" x="60.00" y="-0.64" incLanes=":A2_2_0 A2s_A2_1 A2s_A2_2" intLanes=":A2_5_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_12_0 :A2_13_0 :A2_14_0 :A2_15_0 :A2_16_0 :A2_17_0 :A2_17_1 :A2_19_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_26_0 :A2_27_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_30_0" type="internal" x="56.49" y="6.40" incLanes=":A2_3_0 A2n_A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_8_0 :A2_10_0 :A2_12_0 :A2_16_0 :A2_20_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_30_1" type="internal" x="56.49" y="3.93" incLanes=":A2_3_1 A2n_A2_1" intLanes=":A2_1_0 :A2_2_0 :A2_8_0 :A2_10_0 :A2_12_0 :A2_16_0 :A2_20_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_31_0" type="internal" x="59.93" y="6.08" incLanes=":A2_6_0 A2s_A2_1 A2s_A2_2" intLanes=":A2_8_0 :A2_9_0 :A2_10_0 :A2_12_0 :A2_13_0 :A2_14_0 :A2_15_0 :A2_16_0 :A2_17_0 :A2_17_1 :A2_19_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_26_0 :A2_27_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_32_0" type="internal" x="65.66" y="7.90" incLanes=":A2_7_0" intLanes=":A2_15_0 :A2_19_0 :A2_23_0 :A2_27_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_33_0" type="internal" x="59.65" y="-0.00" incLanes=":A2_9_0 A1_A2_1 A1_A2_2 A1_A2_3" intLanes=":A2_1_0 :A2_2_0 :A2_5_0 :A2_6_0 :A2_10_0 :A2_12_0 :A2_15_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_21_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_25_0 :A2_26_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_34_0" type="internal" x="65.31" y="2.24" incLanes=":A2_11_0 A3_A2_1 A3_A2_2" intLanes=":A2_8_0 :A2_9_0 :A2_10_0 :A2_15_0 :A2_19_0 :A2_23_0 :A2_27_0 :A2_c0_0 :A2_c1_0"/>
    <junction id=":A2_35_0" type="internal" x="64.72" y="0.31" incLanes=":A2_13_0 A1_A2_1 A1_A2_2 A1_A2_3" intLanes=":A2_1_0 :A2_2_0 :A2_5_0 :A2_6_0 :A2_15_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_21_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_25_0 :A2_26_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_36_0" type="internal" x="64.20" y="-9.94" incLanes=":A2_14_0" intLanes=":A2_2_0 :A2_6_0 :A2_22_0 :A2_24_0 :A2_26_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_37_0" type="internal" x="60.00" y="0.64" incLanes=":A2_16_0 A2n_A2_1 A2n_A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_2_0 :A2_3_0 :A2_3_1 :A2_5_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_12_0 :A2_13_0 :A2_19_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_26_0 :A2_27_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_38_0" type="internal" x="63.51" y="-6.40" incLanes=":A2_17_0 A2s_A2_1" intLanes=":A2_2_0 :A2_6_0 :A2_15_0 :A2_16_0 :A2_22_0 :A2_24_0 :A2_26_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_38_1" type="internal" x="63.51" y="-3.93" incLanes=":A2_17_1 A2s_A2_1" intLanes=":A2_2_0 :A2_6_0 :A2_15_0 :A2_16_0 :A2_22_0 :A2_24_0 :A2_26_0 :A2_c1_0 :A2_c2_0"/>
    <junction id=":A2_39_0" type="internal" x="60.07" y="-6.08" incLanes=":A2_20_0 A2n_A2_1 A2n_A2_2" intLanes=":A2_0_0 :A2_1_0 :A2_2_0 :A2_3_0 :A2_3_1 :A2_5_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_12_0 :A2_13_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_26_0 :A2_27_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_40_0" type="internal" x="54.34" y="-7.90" incLanes=":A2_21_0" intLanes=":A2_1_0 :A2_5_0 :A2_9_0 :A2_13_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_41_0" type="internal" x="60.35" y="0.00" incLanes=":A2_23_0 :A2_9_0 A3_A2_1 A3_A2_2 A3_A2_3" intLanes=":A2_33_0 :A2_1_0 :A2_2_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_12_0 :A2_15_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_24_0 :A2_26_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A2_42_0" type="internal" x="54.69" y="-2.24" incLanes=":A2_25_0 A1_A2_1 A1_A2_2" intLanes=":A2_1_0 :A2_5_0 :A2_9_0 :A2_13_0 :A2_22_0 :A2_23_0 :A2_24_0 :A2_c2_0 :A2_c3_0"/>
    <junction id=":A2_43_0" type="internal" x="55.28" y="-0.31" incLanes=":A2_27_0 :A2_9_0 A3_A2_1 A3_A2_2 A3_A2_3" intLanes=":A2_33_0 :A2_1_0 :A2_2_0 :A2_5_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_12_0 :A2_15_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_c0_0 :A2_c3_0"/>
    <junction id=":A3_28_0" type="internal" x="245.66" y="7.90" incLanes=":A3_7_0" intLanes=":A3_15_0 :A3_19_0 :A3_23_0 :A3_27_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_29_0" type="internal" x="239.65" y="0.00" incLanes=":A3_9_0 A2_A3_1 A2_A3_2 A2_A3_3" intLanes=":A3_1_0 :A3_2_0 :A3_5_0 :A3_6_0 :A3_10_0 :A3_12_0 :A3_15_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_21_0 :A3_22_0 :A3_23_0 :A3_24_0 :A3_25_0 :A3_26_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_30_0" type="internal" x="245.31" y="2.24" incLanes=":A3_11_0 A4_A3_1 A4_A3_2" intLanes=":A3_8_0 :A3_9_0 :A3_10_0 :A3_15_0 :A3_19_0 :A3_23_0 :A3_27_0 :A3_c0_0 :A3_c1_0"/>
    <junction id=":A3_31_0" type="internal" x="244.72" y="0.31" incLanes=":A3_13_0 A2_A3_1 A2_A3_2 A2_A3_3" intLanes=":A3_1_0 :A3_2_0 :A3_5_0 :A3_6_0 :A3_15_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_21_0 :A3_22_0 :A3_23_0 :A3_24_0 :A3_25_0 :A3_26_0 :A3_c1_0 :A3_c2_0"/>
    <junction id=":A3_32_0" type="internal" x="234.34" y="-7.90" incLanes=":A3_21_0" intLanes=":A3_1_0 :A3_5_0 :A3_9_0 :A3_13_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_33_0" type="internal" x="240.35" y="-0.00" incLanes=":A3_23_0 :A3_9_0 A4_A3_1 A4_A3_2 A4_A3_3" intLanes=":A3_29_0 :A3_1_0 :A3_2_0 :A3_5_0 :A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0 :A3_11_0 :A3_12_0 :A3_15_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_24_0 :A3_26_0 :A3_c0_0 :A3_c3_0"/>
    <junction id=":A3_34_0" type="internal" x="234.69" y="-2.24" incLanes=":A3_25_0 A2_A3_1 A2_A3_2" intLanes=":A3_1_0 :A3_5_0 :A3_9_0 :A3_13_0 :A3_22_0 :A3_23_0 :A3_24_0 :A3_c2_0 :A3_c3_0"/>
    <junction id=":A3_35_0" type="internal" x="235.28" y="-0.31" incLanes=":A3_27_0 :A3_9_0 A4_A3_1 A4_A3_2 A4_A3_3" intLanes=":A3_29_0 :A3_1_0 :A3_2_0 :A3_5_0 :A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0 :A3_11_0 :A3_12_0 :A3_15_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_c0_0 :A3_c3_0"/>

    <connection from="A0_A1" to="A1_A1s" fromLane="1" toLane="1" via=":A1_21_0" dir="r" state="m"/>
    <connection from="A0_A1" to="A1_A2" fromLane="1" toLane="1" via=":A1_22_0" dir="s" state="M"/>
    <connection from="A0_A1" to="A1_A1n" fromLane="1" toLane="1" via=":A1_23_0" dir="l" state="m"/>
    <connection from="A0_A1" to="A1_A2" fromLane="2" toLane="2" via=":A1_24_0" dir="s" state="M"/>
    <connection from="A0_A1" to="A1_A1s" fromLane="3" toLane="2" via=":A1_25_0" dir="r" state="m"/>
    <connection from="A0_A1" to="A1_A2" fromLane="3" toLane="3" via=":A1_26_0" dir="s" state="M"/>
    <connection from="A0_A1" to="A1_A1n" fromLane="3" toLane="2" via=":A1_27_0" dir="l" state="m"/>
    <connection from="A1_A2" to="A2_A2s" fromLane="1" toLane="1" via=":A2_21_0" tl="A2" linkIndex="21" dir="r" state="o"/>
    <connection from="A1_A2" to="A2_A3" fromLane="1" toLane="1" via=":A2_22_0" tl="A2" linkIndex="22" dir="s" state="o"/>
    <connection from="A1_A2" to="A2_A2n" fromLane="1" toLane="1" via=":A2_23_0" tl="A2" linkIndex="23" dir="l" state="o"/>
    <connection from="A1_A2" to="A2_A3" fromLane="2" toLane="2" via=":A2_24_0" tl="A2" linkIndex="24" dir="s" state="o"/>
    <connection from="A1_A2" to="A2_A2s" fromLane="3" toLane="2" via=":A2_25_0" tl="A2" linkIndex="25" dir="r" state="o"/>
    <connection from="A1_A2" to="A2_A3" fromLane="3" toLane="3" via=":A2_26_0" tl="A2" linkIndex="26" dir="s" state="o"/>
    <connection from="A1_A2" to="A2_A2n" fromLane="3" toLane="2" via=":A2_27_0" tl="A2" linkIndex="27" dir="l" state="o"/>
    <connection from="A1n_A1" to="A1_A0" fromLane="1" toLane="1" via=":A1_0_0" dir="r" state="m"/>
    <connection from="A1n_A1" to="A1_A1s" fromLane="1" toLane="1" via=":A1_1_0" dir="s" state="m"/>
    <connection from="A1n_A1" to="A1_A2" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A1n_A1" to="A1_A0" fromLane="2" toLane="2" via=":A1_3_0" dir="r" state="m"/>
    <connection from="A1n_A1" to="A1_A0" fromLane="2" toLane="3" via=":A1_3_1" dir="r" state="m"/>
    <connection from="A1n_A1" to="A1_A1s" fromLane="2" toLane="2" via=":A1_5_0" dir="s" state="m"/>
    <connection from="A1n_A1" to="A1_A2" fromLane="2" toLane="3" via=":A1_6_0" dir="l" state="m"/>
    <connection from="A1s_A1" to="A1_A2" fromLane="1" toLane="1" via=":A1_14_0" dir="r" state="m"/>
    <connection from="A1s_A1" to="A1_A1n" fromLane="1" toLane="1" via=":A1_15_0" dir="s" state="m"/>
    <connection from="A1s_A1" to="A1_A0" fromLane="1" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from="A1s_A1" to="A1_A2" fromLane="2" toLane="2" via=":A1_17_0" dir="r" state="m"/>
    <connection from="A1s_A1" to="A1_A2" fromLane="2" toLane="3" via=":A1_17_1" dir="r" state="m"/>
    <connection from="A1s_A1" to="A1_A1n" fromLane="2" toLane="2" via=":A1_19_0" dir="s" state="m"/>
    <connection from="A1s_A1" to="A1_A0" fromLane="2" toLane="3" via=":A1_20_0" dir="l" state="m"/>
    <connection from="A2_A1" to="A1_A1n" fromLane="1" toLane="1" via=":A1_7_0" dir="r" state="m"/>
    <connection from="A2_A1" to="A1_A0" fromLane="1" toLane="1" via=":A1_8_0" dir="s" state="M"/>
    <connection from="A2_A1" to="A1_A1s" fromLane="1" toLane="1" via=":A1_9_0" dir="l" state="m"/>
    <connection from="A2_A1" to="A1_A0" fromLane="2" toLane="2" via=":A1_10_0" dir="s" state="M"/>
    <connection from="A2_A1" to="A1_A1n" fromLane="3" toLane="2" via=":A1_11_0" dir="r" state="m"/>
    <connection from="A2_A1" to="A1_A0" fromLane="3" toLane="3" via=":A1_12_0" dir="s" state="M"/>
    <connection from="A2_A1" to="A1_A1s" fromLane="3" toLane="2" via=":A1_13_0" dir="l" state="m"/>
    <connection from="A2_A3" to="A3_A3s" fromLane="1" toLane="1" via=":A3_21_0" dir="r" state="m"/>
    <connection from="A2_A3" to="A3_A4" fromLane="1" toLane="1" via=":A3_22_0" dir="s" state="M"/>
    <connection from="A2_A3" to="A3_A3n" fromLane="1" toLane="1" via=":A3_23_0" dir="l" state="m"/>
    <connection from="A2_A3" to="A3_A4" fromLane="2" toLane="2" via=":A3_24_0" dir="s" state="M"/>
    <connection from="A2_A3" to="A3_A3s" fromLane="3" toLane="2" via=":A3_25_0" dir="r" state="m"/>
    <connection from="A2_A3" to="A3_A4" fromLane="3" toLane="3" via=":A3_26_0" dir="s" state="M"/>
    <connection from="A2_A3" to="A3_A3n" fromLane="3" toLane="2" via=":A3_27_0" dir="l" state="m"/>
    <connection from="A2n_A2" to="A2_A1" fromLane="1" toLane="1" via=":A2_0_0" tl="A2" linkIndex="0" dir="r" state="o"/>
    <connection from="A2n_A2" to="A2_A2s" fromLane="1" toLane="1" via=":A2_1_0" tl="A2" linkIndex="1" dir="s" state="o"/>
    <connection from="A2n_A2" to="A2_A3" fromLane="1" toLane="1" via=":A2_2_0" tl="A2" linkIndex="2" dir="l" state="o"/>
    <connection from="A2n_A2" to="A2_A1" fromLane="2" toLane="2" via=":A2_3_0" tl="A2" linkIndex="3" dir="r" state="o"/>
    <connection from="A2n_A2" to="A2_A1" fromLane="2" toLane="3" via=":A2_3_1" tl="A2" linkIndex="4" dir="r" state="o"/>
    <connection from="A2n_A2" to="A2_A2s" fromLane="2" toLane="2" via=":A2_5_0" tl="A2" linkIndex="5" dir="s" state="o"/>
    <connection from="A2n_A2" to="A2_A3" fromLane="2" toLane="3" via=":A2_6_0" tl="A2" linkIndex="6" dir="l" state="o"/>
    <connection from="A2s_A2" to="A2_A3" fromLane="1" toLane="1" via=":A2_14_0" tl="A2" linkIndex="14" dir="r" state="o"/>
    <connection from="A2s_A2" to="A2_A2n" fromLane="1" toLane="1" via=":A2_15_0" tl="A2" linkIndex="15" dir="s" state="o"/>
    <connection from="A2s_A2" to="A2_A1" fromLane="1" toLane="1" via=":A2_16_0" tl="A2" linkIndex="16" dir="l" state="o"/>
    <connection from="A2s_A2" to="A2_A3" fromLane="2" toLane="2" via=":A2_17_0" tl="A2" linkIndex="17" dir="r" state="o"/>
    <connection from="A2s_A2" to="A2_A3" fromLane="2" toLane="3" via=":A2_17_1" tl="A2" linkIndex="18" dir="r" state="o"/>
    <connection from="A2s_A2" to="A2_A2n" fromLane="2" toLane="2" via=":A2_19_0" tl="A2" linkIndex="19" dir="s" state="o"/>
    <connection from="A2s_A2" to="A2_A1" fromLane="2" toLane="3" via=":A2_20_0" tl="A2" linkIndex="20" dir="l" state="o"/>
    <connection from="A3_A2" to="A2_A2n" fromLane="1" toLane="1" via=":A2_7_0" tl="A2" linkIndex="7" dir="r" state="o"/>
    <connection from="A3_A2" to="A2_A1" fromLane="1" toLane="1" via=":A2_8_0" tl="A2" linkIndex="8" dir="s" state="o"/>
    <connection from="A3_A2" to="A2_A2s" fromLane="1" toLane="1" via=":A2_9_0" tl="A2" linkIndex="9" dir="l" state="o"/>
    <connection from="A3_A2" to="A2_A1" fromLane="2" toLane="2" via=":A2_10_0" tl="A2" linkIndex="10" dir="s" state="o"/>
    <connection from="A3_A2" to="A2_A2n" fromLane="3" toLane="2" via=":A2_11_0" tl="A2" linkIndex="11" dir="r" state="o"/>
    <connection from="A3_A2" to="A2_A1" fromLane="3" toLane="3" via=":A2_12_0" tl="A2" linkIndex="12" dir="s" state="o"/>
    <connection from="A3_A2" to="A2_A2s" fromLane="3" toLane="2" via=":A2_13_0" tl="A2" linkIndex="13" dir="l" state="o"/>
    <connection from="A3n_A3" to="A3_A2" fromLane="1" toLane="1" via=":A3_0_0" dir="r" state="m"/>
    <connection from="A3n_A3" to="A3_A3s" fromLane="1" toLane="1" via=":A3_1_0" dir="s" state="m"/>
    <connection from="A3n_A3" to="A3_A4" fromLane="1" toLane="1" via=":A3_2_0" dir="l" state="m"/>
    <connection from="A3n_A3" to="A3_A2" fromLane="2" toLane="2" via=":A3_3_0" dir="r" state="m"/>
    <connection from="A3n_A3" to="A3_A2" fromLane="2" toLane="3" via=":A3_3_1" dir="r" state="m"/>
    <connection from="A3n_A3" to="A3_A3s" fromLane="2" toLane="2" via=":A3_5_0" dir="s" state="m"/>
    <connection from="A3n_A3" to="A3_A4" fromLane="2" toLane="3" via=":A3_6_0" dir="l" state="m"/>
    <connection from="A3s_A3" to="A3_A4" fromLane="1" toLane="1" via=":A3_14_0" dir="r" state="m"/>
    <connection from="A3s_A3" to="A3_A3n" fromLane="1" toLane="1" via=":A3_15_0" dir="s" state="m"/>
    <connection from="A3s_A3" to="A3_A2" fromLane="1" toLane="1" via=":A3_16_0" dir="l" state="m"/>
    <connection from="A3s_A3" to="A3_A4" fromLane="2" toLane="2" via=":A3_17_0" dir="r" state="m"/>
    <connection from="A3s_A3" to="A3_A4" fromLane="2" toLane="3" via=":A3_17_1" dir="r" state="m"/>
    <connection from="A3s_A3" to="A3_A3n" fromLane="2" toLane="2" via=":A3_19_0" dir="s" state="m"/>
    <connection from="A3s_A3" to="A3_A2" fromLane="2" toLane="3" via=":A3_20_0" dir="l" state="m"/>
    <connection from="A4_A3" to="A3_A3n" fromLane="1" toLane="1" via=":A3_7_0" dir="r" state="m"/>
    <connection from="A4_A3" to="A3_A2" fromLane="1" toLane="1" via=":A3_8_0" dir="s" state="M"/>
    <connection from="A4_A3" to="A3_A3s" fromLane="1" toLane="1" via=":A3_9_0" dir="l" state="m"/>
    <connection from="A4_A3" to="A3_A2" fromLane="2" toLane="2" via=":A3_10_0" dir="s" state="M"/>
    <connection from="A4_A3" to="A3_A3n" fromLane="3" toLane="2" via=":A3_11_0" dir="r" state="m"/>
    <connection from="A4_A3" to="A3_A2" fromLane="3" toLane="3" via=":A3_12_0" dir="s" state="M"/>
    <connection from="A4_A3" to="A3_A3s" fromLane="3" toLane="2" via=":A3_13_0" dir="l" state="m"/>

    <connection from=":A1_0" to="A1_A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_1" to="A1_A1s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1_A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1_A0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":A1_3" to="A1_A0" fromLane="1" toLane="3" dir="r" state="M"/>
    <connection from=":A1_5" to="A1_A1s" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A1_6" to="A1_A2" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":A1_7" to="A1_A1n" fromLane="0" toLane="1" via=":A1_28_0" dir="r" state="m"/>
    <connection from=":A1_28" to="A1_A1n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_8" to="A1_A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_9" to="A1_A1s" fromLane="0" toLane="1" via=":A1_29_0" dir="l" state="m"/>
    <connection from=":A1_29" to="A1_A1s" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_10" to="A1_A0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A1_11" to="A1_A1n" fromLane="0" toLane="2" via=":A1_30_0" dir="r" state="m"/>
    <connection from=":A1_30" to="A1_A1n" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A1_12" to="A1_A0" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":A1_13" to="A1_A1s" fromLane="0" toLane="2" via=":A1_31_0" dir="l" state="m"/>
    <connection from=":A1_31" to="A1_A1s" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_14" to="A1_A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_15" to="A1_A1n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_16" to="A1_A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_17" to="A1_A2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":A1_17" to="A1_A2" fromLane="1" toLane="3" dir="r" state="M"/>
    <connection from=":A1_19" to="A1_A1n" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A1_20" to="A1_A0" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":A1_21" to="A1_A1s" fromLane="0" toLane="1" via=":A1_32_0" dir="r" state="m"/>
    <connection from=":A1_32" to="A1_A1s" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A1_22" to="A1_A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_23" to="A1_A1n" fromLane="0" toLane="1" via=":A1_33_0" dir="l" state="m"/>
    <connection from=":A1_33" to="A1_A1n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_24" to="A1_A2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A1_25" to="A1_A1s" fromLane="0" toLane="2" via=":A1_34_0" dir="r" state="m"/>
    <connection from=":A1_34" to="A1_A1s" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A1_26" to="A1_A2" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":A1_27" to="A1_A1n" fromLane="0" toLane="2" via=":A1_35_0" dir="l" state="m"/>
    <connection from=":A1_35" to="A1_A1n" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_0" to="A2_A1" fromLane="0" toLane="1" via=":A2_28_0" dir="r" state="m"/>
    <connection from=":A2_28" to="A2_A1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_1" to="A2_A2s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_2" to="A2_A3" fromLane="0" toLane="1" via=":A2_29_0" dir="l" state="m"/>
    <connection from=":A2_29" to="A2_A3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_3" to="A2_A1" fromLane="0" toLane="2" via=":A2_30_0" dir="r" state="m"/>
    <connection from=":A2_30" to="A2_A1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A2_3" to="A2_A1" fromLane="1" toLane="3" via=":A2_30_1" dir="r" state="m"/>
    <connection from=":A2_30" to="A2_A1" fromLane="1" toLane="3" dir="r" state="m"/>
    <connection from=":A2_5" to="A2_A2s" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A2_6" to="A2_A3" fromLane="0" toLane="3" via=":A2_31_0" dir="l" state="m"/>
    <connection from=":A2_31" to="A2_A3" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":A2_7" to="A2_A2n" fromLane="0" toLane="1" via=":A2_32_0" dir="r" state="m"/>
    <connection from=":A2_32" to="A2_A2n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_8" to="A2_A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_9" to="A2_A2s" fromLane="0" toLane="1" via=":A2_33_0" dir="l" state="m"/>
    <connection from=":A2_33" to="A2_A2s" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_10" to="A2_A1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A2_11" to="A2_A2n" fromLane="0" toLane="2" via=":A2_34_0" dir="r" state="m"/>
    <connection from=":A2_34" to="A2_A2n" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A2_12" to="A2_A1" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":A2_13" to="A2_A2s" fromLane="0" toLane="2" via=":A2_35_0" dir="l" state="m"/>
    <connection from=":A2_35" to="A2_A2s" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A2_14" to="A2_A3" fromLane="0" toLane="1" via=":A2_36_0" dir="r" state="m"/>
    <connection from=":A2_36" to="A2_A3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_15" to="A2_A2n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_16" to="A2_A1" fromLane="0" toLane="1" via=":A2_37_0" dir="l" state="m"/>
    <connection from=":A2_37" to="A2_A1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_17" to="A2_A3" fromLane="0" toLane="2" via=":A2_38_0" dir="r" state="m"/>
    <connection from=":A2_38" to="A2_A3" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A2_17" to="A2_A3" fromLane="1" toLane="3" via=":A2_38_1" dir="r" state="m"/>
    <connection from=":A2_38" to="A2_A3" fromLane="1" toLane="3" dir="r" state="m"/>
    <connection from=":A2_19" to="A2_A2n" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A2_20" to="A2_A1" fromLane="0" toLane="3" via=":A2_39_0" dir="l" state="m"/>
    <connection from=":A2_39" to="A2_A1" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":A2_21" to="A2_A2s" fromLane="0" toLane="1" via=":A2_40_0" dir="r" state="m"/>
    <connection from=":A2_40" to="A2_A2s" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A2_22" to="A2_A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_23" to="A2_A2n" fromLane="0" toLane="1" via=":A2_41_0" dir="l" state="m"/>
    <connection from=":A2_41" to="A2_A2n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A2_24" to="A2_A3" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A2_25" to="A2_A2s" fromLane="0" toLane="2" via=":A2_42_0" dir="r" state="m"/>
    <connection from=":A2_42" to="A2_A2s" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A2_26" to="A2_A3" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":A2_27" to="A2_A2n" fromLane="0" toLane="2" via=":A2_43_0" dir="l" state="m"/>
    <connection from=":A2_43" to="A2_A2n" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_0" to="A3_A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_1" to="A3_A3s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_2" to="A3_A4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_3" to="A3_A2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":A3_3" to="A3_A2" fromLane="1" toLane="3" dir="r" state="M"/>
    <connection from=":A3_5" to="A3_A3s" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A3_6" to="A3_A4" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":A3_7" to="A3_A3n" fromLane="0" toLane="1" via=":A3_28_0" dir="r" state="m"/>
    <connection from=":A3_28" to="A3_A3n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_8" to="A3_A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_9" to="A3_A3s" fromLane="0" toLane="1" via=":A3_29_0" dir="l" state="m"/>
    <connection from=":A3_29" to="A3_A3s" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_10" to="A3_A2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A3_11" to="A3_A3n" fromLane="0" toLane="2" via=":A3_30_0" dir="r" state="m"/>
    <connection from=":A3_30" to="A3_A3n" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A3_12" to="A3_A2" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":A3_13" to="A3_A3s" fromLane="0" toLane="2" via=":A3_31_0" dir="l" state="m"/>
    <connection from=":A3_31" to="A3_A3s" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A3_14" to="A3_A4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_15" to="A3_A3n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_16" to="A3_A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_17" to="A3_A4" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":A3_17" to="A3_A4" fromLane="1" toLane="3" dir="r" state="M"/>
    <connection from=":A3_19" to="A3_A3n" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A3_20" to="A3_A2" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":A3_21" to="A3_A3s" fromLane="0" toLane="1" via=":A3_32_0" dir="r" state="m"/>
    <connection from=":A3_32" to="A3_A3s" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":A3_22" to="A3_A4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_23" to="A3_A3n" fromLane="0" toLane="1" via=":A3_33_0" dir="l" state="m"/>
    <connection from=":A3_33" to="A3_A3n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A3_24" to="A3_A4" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A3_25" to="A3_A3s" fromLane="0" toLane="2" via=":A3_34_0" dir="r" state="m"/>
    <connection from=":A3_34" to="A3_A3s" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":A3_26" to="A3_A4" fromLane="0" toLane="3" dir="s" state="M"/>
    <connection from=":A3_27" to="A3_A3n" fromLane="0" toLane="2" via=":A3_35_0" dir="l" state="m"/>
    <connection from=":A3_35" to="A3_A3n" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":A0_w0" to="A0_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c3" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w0" to="A1_A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1n_A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1_A1n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1s_A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w3" to=":A1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w3" to="A1_A1s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0_A1" to=":A1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1n_w0" to="A1n_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_A1n" to=":A1n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1s_w0" to="A1s_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_A1s" to=":A1s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c1" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c3" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to=":A2_c3" fromLane="0" toLane="0" tl="A2" linkIndex="31" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2_A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2n_A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" tl="A2" linkIndex="28" dir="s" state="M"/>
    <connection from=":A2_w1" to="A2_A2n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w2" to=":A2_c1" fromLane="0" toLane="0" tl="A2" linkIndex="29" dir="s" state="M"/>
    <connection from=":A2_w2" to="A2_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2s_A2" to=":A2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w3" to=":A2_c2" fromLane="0" toLane="0" tl="A2" linkIndex="30" dir="s" state="M"/>
    <connection from=":A2_w3" to="A2_A2s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1_A2" to=":A2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2n_w0" to="A2n_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_A2n" to=":A2n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2s_w0" to="A2s_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_A2s" to=":A2s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c0" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c1" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c2" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_c3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w0" to=":A3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w0" to="A3_A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3n_A3" to=":A3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w1" to=":A3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w1" to="A3_A3n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A4_A3" to=":A3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w2" to=":A3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w2" to="A3_A4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3s_A3" to=":A3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_w3" to=":A3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A3_w3" to="A3_A3s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2_A3" to=":A3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3n_w0" to="A3n_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_A3n" to=":A3n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3s_w0" to="A3s_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_A3s" to=":A3s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A4_w0" to="A4_A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A3_A4" to=":A4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
