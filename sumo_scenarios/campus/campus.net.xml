<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,0.00,200.00,180.00" origBoundary="-200.00,0.00,200.00,180.00" projParameter="!"/>

    <edge id=":P1_0" function="internal">
        <lane id=":P1_0_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="-62.00,98.00 -62.38,95.38 -63.50,93.50 -65.38,92.38 -68.00,92.00"/>
    </edge>
    <edge id=":P1_1" function="internal">
        <lane id=":P1_1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="-62.00,98.00 -62.00,82.00"/>
    </edge>
    <edge id=":P1_2" function="internal">
        <lane id=":P1_2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="5.23" width="4.00" shape="-62.00,98.00 -61.10,94.45 -60.18,93.18"/>
    </edge>
    <edge id=":P1_12" function="internal">
        <lane id=":P1_12_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="10.05" width="4.00" shape="-60.18,93.18 -58.77,91.23 -55.55,88.90 -52.00,88.00"/>
    </edge>
    <edge id=":P1_3" function="internal">
        <lane id=":P1_3_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="-52.00,92.00 -54.62,92.38 -56.50,93.50 -57.62,95.38 -58.00,98.00"/>
    </edge>
    <edge id=":P1_4" function="internal">
        <lane id=":P1_4_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="-52.00,92.00 -68.00,92.00"/>
    </edge>
    <edge id=":P1_5" function="internal">
        <lane id=":P1_5_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="15.27" width="4.00" shape="-52.00,92.00 -55.55,91.10 -58.77,88.77 -61.10,85.55 -62.00,82.00"/>
    </edge>
    <edge id=":P1_6" function="internal">
        <lane id=":P1_6_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="-58.00,82.00 -57.62,84.62 -56.50,86.50 -54.62,87.62 -52.00,88.00"/>
    </edge>
    <edge id=":P1_7" function="internal">
        <lane id=":P1_7_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="-58.00,82.00 -58.00,98.00"/>
    </edge>
    <edge id=":P1_8" function="internal">
        <lane id=":P1_8_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="5.23" width="4.00" shape="-58.00,82.00 -58.90,85.55 -59.82,86.82"/>
    </edge>
    <edge id=":P1_13" function="internal">
        <lane id=":P1_13_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="10.05" width="4.00" shape="-59.82,86.82 -61.23,88.77 -64.45,91.10 -68.00,92.00"/>
    </edge>
    <edge id=":P1_9" function="internal">
        <lane id=":P1_9_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="-68.00,88.00 -65.38,87.62 -63.50,86.50 -62.38,84.62 -62.00,82.00"/>
    </edge>
    <edge id=":P1_10" function="internal">
        <lane id=":P1_10_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="-68.00,88.00 -52.00,88.00"/>
    </edge>
    <edge id=":P1_11" function="internal">
        <lane id=":P1_11_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="15.27" width="4.00" shape="-68.00,88.00 -64.45,88.90 -61.23,91.23 -58.90,94.45 -58.00,98.00"/>
    </edge>
    <edge id=":P1_w0" function="walkingarea">
        <lane id=":P1_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.78" width="8.00" shape="-64.00,98.00 -56.00,98.00 -55.56,95.78 -55.00,95.00 -54.22,94.44 -53.22,94.11 -52.00,94.00 -52.00,86.00 -54.22,85.56 -55.00,85.00 -55.56,84.22 -55.89,83.22 -56.00,82.00 -64.00,82.00 -64.44,84.22 -65.00,85.00 -65.78,85.56 -66.78,85.89 -68.00,86.00 -68.00,94.00 -65.78,94.44 -65.00,95.00 -64.44,95.78 -64.11,96.78"/>
    </edge>
    <edge id=":P2_0" function="internal">
        <lane id=":P2_0_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="58.00,98.00 57.62,95.38 56.50,93.50 54.62,92.38 52.00,92.00"/>
    </edge>
    <edge id=":P2_1" function="internal">
        <lane id=":P2_1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="58.00,98.00 58.00,82.00"/>
    </edge>
    <edge id=":P2_2" function="internal">
        <lane id=":P2_2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="5.23" width="4.00" shape="58.00,98.00 58.90,94.45 59.82,93.18"/>
    </edge>
    <edge id=":P2_12" function="internal">
        <lane id=":P2_12_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="10.05" width="4.00" shape="59.82,93.18 61.23,91.23 64.45,88.90 68.00,88.00"/>
    </edge>
    <edge id=":P2_3" function="internal">
        <lane id=":P2_3_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="68.00,92.00 65.38,92.38 63.50,93.50 62.38,95.38 62.00,98.00"/>
    </edge>
    <edge id=":P2_4" function="internal">
        <lane id=":P2_4_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="68.00,92.00 52.00,92.00"/>
    </edge>
    <edge id=":P2_5" function="internal">
        <lane id=":P2_5_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="15.27" width="4.00" shape="68.00,92.00 64.45,91.10 61.23,88.77 58.90,85.55 58.00,82.00"/>
    </edge>
    <edge id=":P2_6" function="internal">
        <lane id=":P2_6_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="62.00,82.00 62.38,84.62 63.50,86.50 65.38,87.62 68.00,88.00"/>
    </edge>
    <edge id=":P2_7" function="internal">
        <lane id=":P2_7_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="62.00,82.00 62.00,98.00"/>
    </edge>
    <edge id=":P2_8" function="internal">
        <lane id=":P2_8_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="5.23" width="4.00" shape="62.00,82.00 61.10,85.55 60.18,86.82"/>
    </edge>
    <edge id=":P2_13" function="internal">
        <lane id=":P2_13_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="10.05" width="4.00" shape="60.18,86.82 58.77,88.77 55.55,91.10 52.00,92.00"/>
    </edge>
    <edge id=":P2_9" function="internal">
        <lane id=":P2_9_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="52.00,88.00 54.62,87.62 56.50,86.50 57.62,84.62 58.00,82.00"/>
    </edge>
    <edge id=":P2_10" function="internal">
        <lane id=":P2_10_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="16.00" width="4.00" shape="52.00,88.00 68.00,88.00"/>
    </edge>
    <edge id=":P2_11" function="internal">
        <lane id=":P2_11_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="15.27" width="4.00" shape="52.00,88.00 55.55,88.90 58.77,91.23 61.10,94.45 62.00,98.00"/>
    </edge>
    <edge id=":P2_w0" function="walkingarea">
        <lane id=":P2_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.78" width="8.00" shape="56.00,98.00 64.00,98.00 64.44,95.78 65.00,95.00 65.78,94.44 66.78,94.11 68.00,94.00 68.00,86.00 65.78,85.56 65.00,85.00 64.44,84.22 64.11,83.22 64.00,82.00 56.00,82.00 55.56,84.22 55.00,85.00 54.22,85.56 53.22,85.89 52.00,86.00 52.00,94.00 54.22,94.44 55.00,95.00 55.56,95.78 55.89,96.78"/>
    </edge>
    <edge id=":PE_w0" function="walkingarea">
        <lane id=":PE_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.00" width="8.00" shape="160.00,90.00 160.00,94.00 160.00,86.00 160.00,90.00"/>
    </edge>
    <edge id=":PW_w0" function="walkingarea">
        <lane id=":PW_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.00" width="8.00" shape="-160.00,90.00 -160.00,86.00 -160.00,94.00 -160.00,90.00"/>
    </edge>
    <edge id=":Q1_0" function="internal">
        <lane id=":Q1_0_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="-56.00,182.00 -58.62,181.62 -60.50,180.50 -61.62,178.62 -62.00,176.00"/>
    </edge>
    <edge id=":Q1_1" function="internal">
        <lane id=":Q1_1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="4.36" length="3.23" width="4.00" shape="-58.00,176.00 -57.88,176.88 -57.50,177.50 -56.88,177.88 -56.00,178.00"/>
    </edge>
    <edge id=":Q1_w0" function="walkingarea">
        <lane id=":Q1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.33" width="8.00" shape="-56.00,184.00 -56.00,176.00 -64.00,176.00 -63.78,178.44 -63.11,180.44 -62.00,182.00 -60.44,183.11 -58.44,183.78"/>
    </edge>
    <edge id=":Q2_0" function="internal">
        <lane id=":Q2_0_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="9.68" width="4.00" shape="62.00,176.00 61.62,178.62 60.50,180.50 58.62,181.62 56.00,182.00"/>
    </edge>
    <edge id=":Q2_1" function="internal">
        <lane id=":Q2_1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="4.36" length="3.23" width="4.00" shape="56.00,178.00 56.88,177.88 57.50,177.50 57.88,176.88 58.00,176.00"/>
    </edge>
    <edge id=":Q2_w0" function="walkingarea">
        <lane id=":Q2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.33" width="8.00" shape="64.00,176.00 56.00,176.00 56.00,184.00 58.44,183.78 60.44,183.11 62.00,182.00 63.11,180.44 63.78,178.44"/>
    </edge>
    <edge id=":R1_0" function="internal">
        <lane id=":R1_0_0" index="0" allow="bicycle" speed="5.29" length="5.34" width="1.50" shape="-63.25,8.20 -63.39,6.34 -63.81,5.01 -64.52,4.22 -65.50,3.95"/>
        <lane id=":R1_0_1" index="1" allow="delivery bicycle scooter" speed="6.35" length="8.30" width="3.20" shape="-62.00,8.20 -62.22,5.31 -62.88,3.25 -63.97,2.01 -65.50,1.60"/>
    </edge>
    <edge id=":R1_2" function="internal">
        <lane id=":R1_2_0" index="0" allow="delivery bicycle scooter" speed="8.02" length="14.00" width="3.20" shape="-62.00,8.20 -61.53,3.91 -60.12,0.85 -57.78,-0.99 -54.50,-1.60"/>
    </edge>
    <edge id=":R1_3" function="internal">
        <lane id=":R1_3_0" index="0" allow="bicycle" speed="4.95" length="5.34" width="1.50" shape="-54.50,3.95 -55.48,4.22 -56.19,5.01 -56.61,6.34 -56.75,8.20"/>
    </edge>
    <edge id=":R1_4" function="internal">
        <lane id=":R1_4_0" index="0" allow="bicycle" speed="13.89" length="11.00" width="1.50" shape="-54.50,3.95 -65.50,3.95"/>
    </edge>
    <edge id=":R1_5" function="internal">
        <lane id=":R1_5_0" index="0" allow="delivery bicycle scooter" speed="6.27" length="3.51" width="4.00" shape="-54.50,1.60 -56.03,2.01 -57.12,3.25 -57.21,3.51"/>
    </edge>
    <edge id=":R1_6" function="internal">
        <lane id=":R1_6_0" index="0" disallow="pedestrian" speed="13.89" length="11.00" width="3.20" shape="-54.50,1.60 -65.50,1.60"/>
    </edge>
    <edge id=":R1_10" function="internal">
        <lane id=":R1_10_0" index="0" allow="delivery bicycle scooter" speed="6.27" length="4.79" width="4.00" shape="-57.21,3.51 -57.78,5.31 -58.00,8.20"/>
    </edge>
    <edge id=":R1_7" function="internal">
        <lane id=":R1_7_0" index="0" allow="bicycle" speed="13.89" length="11.00" width="1.50" shape="-65.50,-3.95 -54.50,-3.95"/>
        <lane id=":R1_7_1" index="1" disallow="pedestrian" speed="13.89" length="11.00" width="3.20" shape="-65.50,-1.60 -54.50,-1.60"/>
    </edge>
    <edge id=":R1_9" function="internal">
        <lane id=":R1_9_0" index="0" allow="delivery bicycle scooter" speed="7.95" length="3.34" width="4.00" shape="-65.50,-1.60 -62.22,-0.99"/>
    </edge>
    <edge id=":R1_11" function="internal">
        <lane id=":R1_11_0" index="0" allow="delivery bicycle scooter" speed="7.95" length="10.66" width="4.00" shape="-62.22,-0.99 -59.87,0.85 -58.47,3.91 -58.00,8.20"/>
    </edge>
    <edge id=":R1_c0" function="crossing" crossingEdges="R1_R2 R2_R1">
        <lane id=":R1_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="-56.50,-4.70 -56.50,4.70" outlineShape="-54.50,-4.70 -54.50,4.70 -58.50,4.70 -58.50,-4.70"/>
    </edge>
    <edge id=":R1_w0" function="walkingarea">
        <lane id=":R1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.10" width="4.00" shape="-65.50,4.70 -65.50,6.70 -64.00,8.20 -60.00,8.20 -56.00,8.20 -54.50,6.70 -54.50,4.70 -58.50,4.70"/>
    </edge>
    <edge id=":R1_w1" function="walkingarea">
        <lane id=":R1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.43" width="4.00" shape="-58.50,-4.70 -54.50,-4.70 -54.50,-6.70 -65.50,-6.70 -65.50,-4.70"/>
    </edge>
    <edge id=":R2_0" function="internal">
        <lane id=":R2_0_0" index="0" allow="bicycle" speed="5.29" length="5.34" width="1.50" shape="56.75,8.20 56.61,6.34 56.19,5.01 55.48,4.22 54.50,3.95"/>
        <lane id=":R2_0_1" index="1" allow="delivery bicycle scooter" speed="6.35" length="8.30" width="3.20" shape="58.00,8.20 57.78,5.31 57.12,3.25 56.03,2.01 54.50,1.60"/>
    </edge>
    <edge id=":R2_2" function="internal">
        <lane id=":R2_2_0" index="0" allow="delivery bicycle scooter" speed="8.02" length="14.00" width="3.20" shape="58.00,8.20 58.47,3.91 59.88,0.85 62.22,-0.99 65.50,-1.60"/>
    </edge>
    <edge id=":R2_3" function="internal">
        <lane id=":R2_3_0" index="0" allow="bicycle" speed="4.95" length="5.34" width="1.50" shape="65.50,3.95 64.52,4.22 63.81,5.01 63.39,6.34 63.25,8.20"/>
    </edge>
    <edge id=":R2_4" function="internal">
        <lane id=":R2_4_0" index="0" allow="bicycle" speed="13.89" length="11.00" width="1.50" shape="65.50,3.95 54.50,3.95"/>
    </edge>
    <edge id=":R2_5" function="internal">
        <lane id=":R2_5_0" index="0" allow="delivery bicycle scooter" speed="6.27" length="3.51" width="4.00" shape="65.50,1.60 63.97,2.01 62.87,3.25 62.79,3.51"/>
    </edge>
    <edge id=":R2_6" function="internal">
        <lane id=":R2_6_0" index="0" disallow="pedestrian" speed="13.89" length="11.00" width="3.20" shape="65.50,1.60 54.50,1.60"/>
    </edge>
    <edge id=":R2_10" function="internal">
        <lane id=":R2_10_0" index="0" allow="delivery bicycle scooter" speed="6.27" length="4.79" width="4.00" shape="62.79,3.51 62.22,5.31 62.00,8.20"/>
    </edge>
    <edge id=":R2_7" function="internal">
        <lane id=":R2_7_0" index="0" allow="bicycle" speed="13.89" length="11.00" width="1.50" shape="54.50,-3.95 65.50,-3.95"/>
        <lane id=":R2_7_1" index="1" disallow="pedestrian" speed="13.89" length="11.00" width="3.20" shape="54.50,-1.60 65.50,-1.60"/>
    </edge>
    <edge id=":R2_9" function="internal">
        <lane id=":R2_9_0" index="0" allow="delivery bicycle scooter" speed="7.95" length="3.34" width="4.00" shape="54.50,-1.60 57.78,-0.99"/>
    </edge>
    <edge id=":R2_11" function="internal">
        <lane id=":R2_11_0" index="0" allow="delivery bicycle scooter" speed="7.95" length="10.66" width="4.00" shape="57.78,-0.99 60.12,0.85 61.53,3.91 62.00,8.20"/>
    </edge>
    <edge id=":R2_c0" function="crossing" crossingEdges="R2_RE RE_R2">
        <lane id=":R2_c0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="4.00" shape="63.50,-4.70 63.50,4.70" outlineShape="65.50,-4.70 65.50,4.80 65.50,4.70 61.50,4.70 61.50,-4.70"/>
    </edge>
    <edge id=":R2_w0" function="walkingarea">
        <lane id=":R2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.10" width="4.00" shape="54.50,4.70 54.50,6.70 56.00,8.20 60.00,8.20 64.00,8.20 65.50,6.70 65.50,4.70 61.50,4.70"/>
    </edge>
    <edge id=":R2_w1" function="walkingarea">
        <lane id=":R2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.43" width="4.00" shape="61.50,-4.70 65.50,-4.70 65.50,-6.70 54.50,-6.70 54.50,-4.70"/>
    </edge>
    <edge id=":RE_w0" function="walkingarea">
        <lane id=":RE_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="200.00,4.70 200.00,6.70 200.00,-6.70 200.00,-4.70"/>
    </edge>
    <edge id=":RW_w0" function="walkingarea">
        <lane id=":RW_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.40" width="2.00" shape="-200.00,-4.70 -200.00,-6.70 -200.00,6.70 -200.00,4.70"/>
    </edge>

    <edge id="P1_P2" from="P1" to="P2" priority="1">
        <lane id="P1_P2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="104.00" width="4.00" shape="-52.00,88.00 52.00,88.00"/>
    </edge>
    <edge id="P1_PW" from="P1" to="PW" priority="1">
        <lane id="P1_PW_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="92.00" width="4.00" shape="-68.00,92.00 -160.00,92.00"/>
    </edge>
    <edge id="P1_Q1" from="P1" to="Q1" priority="1">
        <lane id="P1_Q1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="78.00" width="4.00" shape="-58.00,98.00 -58.00,176.00"/>
    </edge>
    <edge id="P1_R1" from="P1" to="R1" priority="1">
        <lane id="P1_R1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="73.80" width="4.00" shape="-62.00,82.00 -62.00,8.20"/>
    </edge>
    <edge id="P2_P1" from="P2" to="P1" priority="1">
        <lane id="P2_P1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="104.00" width="4.00" shape="52.00,92.00 -52.00,92.00"/>
    </edge>
    <edge id="P2_PE" from="P2" to="PE" priority="1">
        <lane id="P2_PE_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="92.00" width="4.00" shape="68.00,88.00 160.00,88.00"/>
    </edge>
    <edge id="P2_Q2" from="P2" to="Q2" priority="1">
        <lane id="P2_Q2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="78.00" width="4.00" shape="62.00,98.00 62.00,176.00"/>
    </edge>
    <edge id="P2_R2" from="P2" to="R2" priority="1">
        <lane id="P2_R2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="73.80" width="4.00" shape="58.00,82.00 58.00,8.20"/>
    </edge>
    <edge id="PE_P2" from="PE" to="P2" priority="1">
        <lane id="PE_P2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="92.00" width="4.00" shape="160.00,92.00 68.00,92.00"/>
    </edge>
    <edge id="PW_P1" from="PW" to="P1" priority="1">
        <lane id="PW_P1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="92.00" width="4.00" shape="-160.00,88.00 -68.00,88.00"/>
    </edge>
    <edge id="Q1_P1" from="Q1" to="P1" priority="1">
        <lane id="Q1_P1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="78.00" width="4.00" shape="-62.00,176.00 -62.00,98.00"/>
    </edge>
    <edge id="Q1_Q2" from="Q1" to="Q2" priority="1">
        <lane id="Q1_Q2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="112.00" width="4.00" shape="-56.00,178.00 56.00,178.00"/>
    </edge>
    <edge id="Q2_P2" from="Q2" to="P2" priority="1">
        <lane id="Q2_P2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="78.00" width="4.00" shape="58.00,176.00 58.00,98.00"/>
    </edge>
    <edge id="Q2_Q1" from="Q2" to="Q1" priority="1">
        <lane id="Q2_Q1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="112.00" width="4.00" shape="56.00,182.00 -56.00,182.00"/>
    </edge>
    <edge id="R1_P1" from="R1" to="P1" priority="1">
        <lane id="R1_P1_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="73.80" width="4.00" shape="-58.00,8.20 -58.00,82.00"/>
    </edge>
    <edge id="R1_R2" from="R1" to="R2" priority="1">
        <lane id="R1_R2_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="-54.50,-5.70 54.50,-5.70"/>
        <lane id="R1_R2_1" index="1" allow="bicycle" speed="13.89" length="109.00" width="1.50" shape="-54.50,-3.95 54.50,-3.95"/>
        <lane id="R1_R2_2" index="2" disallow="pedestrian" speed="13.89" length="109.00" width="3.20" shape="-54.50,-1.60 54.50,-1.60"/>
    </edge>
    <edge id="R1_RW" from="R1" to="RW" priority="1">
        <lane id="R1_RW_0" index="0" allow="pedestrian" speed="13.89" length="134.50" width="2.00" shape="-65.50,5.70 -200.00,5.70"/>
        <lane id="R1_RW_1" index="1" allow="bicycle" speed="13.89" length="134.50" width="1.50" shape="-65.50,3.95 -200.00,3.95"/>
        <lane id="R1_RW_2" index="2" disallow="pedestrian" speed="13.89" length="134.50" width="3.20" shape="-65.50,1.60 -200.00,1.60"/>
    </edge>
    <edge id="R2_P2" from="R2" to="P2" priority="1">
        <lane id="R2_P2_0" index="0" allow="pedestrian delivery bicycle scooter" speed="5.00" length="73.80" width="4.00" shape="62.00,8.20 62.00,82.00"/>
    </edge>
    <edge id="R2_R1" from="R2" to="R1" priority="1">
        <lane id="R2_R1_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="54.50,5.70 -54.50,5.70"/>
        <lane id="R2_R1_1" index="1" allow="bicycle" speed="13.89" length="109.00" width="1.50" shape="54.50,3.95 -54.50,3.95"/>
        <lane id="R2_R1_2" index="2" disallow="pedestrian" speed="13.89" length="109.00" width="3.20" shape="54.50,1.60 -54.50,1.60"/>
    </edge>
    <edge id="R2_RE" from="R2" to="RE" priority="1">
        <lane id="R2_RE_0" index="0" allow="pedestrian" speed="13.89" length="134.50" width="2.00" shape="65.50,-5.70 200.00,-5.70"/>
        <lane id="R2_RE_1" index="1" allow="bicycle" speed="13.89" length="134.50" width="1.50" shape="65.50,-3.95 200.00,-3.95"/>
        <lane id="R2_RE_2" index="2" disallow="pedestrian" speed="13.89" length="134.50" width="3.20" shape="65.50,-1.60 200.00,-1.60"/>
    </edge>
    <edge id="RE_R2" from="RE" to="R2" priority="1">
        <lane id="RE_R2_0" index="0" allow="pedestrian" speed="13.89" length="134.50" width="2.00" shape="200.00,5.70 65.50,5.70"/>
        <lane id="RE_R2_1" index="1" allow="bicycle" speed="13.89" length="134.50" width="1.50" shape="200.00,3.95 65.50,3.95"/>
        <lane id="RE_R2_2" index="2" disallow="pedestrian" speed="13.89" length="134.50" width="3.20" shape="200.00,1.60 65.50,1.60"/>
    </edge>
    <edge id="RW_R1" from="RW" to="R1" priority="1">
        <lane id="RW_R1_0" index="0" allow="pedestrian" speed="13.89" length="134.50" width="2.00" shape="-200.00,-5.70 -65.50,-5.70"/>
        <lane id="RW_R1_1" index="1" allow="bicycle" speed="13.89" length="134.50" width="1.50" shape="-200.00,-3.95 -65.50,-3.95"/>
        <lane id="RW_R1_2" index="2" disallow="pedestrian" speed="13.89" length="134.50" width="3.20" shape="-200.00,-1.60 -65.50,-1.60"/>
    </edge>

    <junction id="P1" type="priority" x="-60.00" y="90.00" incLanes="Q1_P1_0 P2_P1_0 R1_P1_0 PW_P1_0" intLanes=":P1_0_0 :P1_1_0 :P1_12_0 :P1_3_0 :P1_4_0 :P1_5_0 :P1_6_0 :P1_7_0 :P1_13_0 :P1_9_0 :P1_10_0 :P1_11_0" shape="-64.00,98.00 -56.00,98.00 -55.56,95.78 -55.00,95.00 -54.22,94.44 -53.22,94.11 -52.00,94.00 -52.00,86.00 -54.22,85.56 -55.00,85.00 -55.56,84.22 -55.89,83.22 -56.00,82.00 -64.00,82.00 -64.44,84.22 -65.00,85.00 -65.78,85.56 -66.78,85.89 -68.00,86.00 -68.00,94.00 -65.78,94.44 -65.00,95.00 -64.44,95.78 -64.11,96.78">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="P2" type="priority" x="60.00" y="90.00" incLanes="Q2_P2_0 PE_P2_0 R2_P2_0 P1_P2_0" intLanes=":P2_0_0 :P2_1_0 :P2_12_0 :P2_3_0 :P2_4_0 :P2_5_0 :P2_6_0 :P2_7_0 :P2_13_0 :P2_9_0 :P2_10_0 :P2_11_0" shape="56.00,98.00 64.00,98.00 64.44,95.78 65.00,95.00 65.78,94.44 66.78,94.11 68.00,94.00 68.00,86.00 65.78,85.56 65.00,85.00 64.44,84.22 64.11,83.22 64.00,82.00 56.00,82.00 55.56,84.22 55.00,85.00 54.22,85.56 53.22,85.89 52.00,86.00 52.00,94.00 54.22,94.44 55.00,95.00 55.56,95.78 55.89,96.78">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="PE" type="dead_end" x="160.00" y="90.00" incLanes="P2_PE_0" intLanes="" shape="160.00,90.00 160.00,86.00 160.00,90.00"/>
    <junction id="PW" type="dead_end" x="-160.00" y="90.00" incLanes="P1_PW_0" intLanes="" shape="-160.00,90.00 -160.00,94.00 -160.00,90.00"/>
    <junction id="Q1" type="priority" x="-60.00" y="180.00" incLanes="Q2_Q1_0 P1_Q1_0" intLanes=":Q1_0_0 :Q1_1_0" shape="-56.00,184.00 -56.00,176.00 -64.00,176.00 -63.78,178.44 -63.11,180.44 -62.00,182.00 -60.44,183.11 -58.44,183.78">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="Q2" type="priority" x="60.00" y="180.00" incLanes="P2_Q2_0 Q1_Q2_0" intLanes=":Q2_0_0 :Q2_1_0" shape="64.00,176.00 56.00,176.00 56.00,184.00 58.44,183.78 60.44,183.11 62.00,182.00 63.11,180.44 63.78,178.44">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="R1" type="priority" x="-60.00" y="0.00" incLanes="P1_R1_0 R2_R1_0 R2_R1_1 R2_R1_2 RW_R1_0 RW_R1_1 RW_R1_2 :R1_w1_0" intLanes=":R1_0_0 :R1_0_1 :R1_2_0 :R1_3_0 :R1_4_0 :R1_10_0 :R1_6_0 :R1_7_0 :R1_7_1 :R1_11_0 :R1_c0_0" shape="-64.00,8.20 -56.00,8.20 -55.83,7.37 -55.62,7.07 -55.33,6.87 -54.96,6.74 -54.50,6.70 -54.50,-6.70 -65.50,-6.70 -65.50,6.70 -64.67,6.87 -64.38,7.08 -64.17,7.37 -64.04,7.74">
        <request index="0"  response="00000010000" foes="00000010000" cont="0"/>
        <request index="1"  response="00001010000" foes="00001010000" cont="0"/>
        <request index="2"  response="11101010000" foes="11101010000" cont="0"/>
        <request index="3"  response="00000000000" foes="11000100000" cont="0"/>
        <request index="4"  response="00000000000" foes="11000100111" cont="0"/>
        <request index="5"  response="00000011000" foes="11000011000" cont="1"/>
        <request index="6"  response="00000000000" foes="11000000110" cont="0"/>
        <request index="7"  response="00000000000" foes="10000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="10000000100" cont="0"/>
        <request index="9"  response="00001111000" foes="00001111100" cont="1"/>
        <request index="10" response="00111111000" foes="00111111100" cont="0"/>
    </junction>
    <junction id="R2" type="priority" x="60.00" y="0.00" incLanes="P2_R2_0 RE_R2_0 RE_R2_1 RE_R2_2 R1_R2_0 R1_R2_1 R1_R2_2 :R2_w1_0" intLanes=":R2_0_0 :R2_0_1 :R2_2_0 :R2_3_0 :R2_4_0 :R2_10_0 :R2_6_0 :R2_7_0 :R2_7_1 :R2_11_0 :R2_c0_0" shape="56.00,8.20 64.00,8.20 64.17,7.37 64.38,7.07 64.67,6.87 65.04,6.74 65.50,6.70 65.50,-6.70 54.50,-6.70 54.50,6.70 55.33,6.87 55.63,7.08 55.83,7.37 55.96,7.74">
        <request index="0"  response="00000010000" foes="00000010000" cont="0"/>
        <request index="1"  response="00001010000" foes="00001010000" cont="0"/>
        <request index="2"  response="11101010000" foes="11101010000" cont="0"/>
        <request index="3"  response="00000000000" foes="11000100000" cont="0"/>
        <request index="4"  response="00000000000" foes="11000100111" cont="0"/>
        <request index="5"  response="00000011000" foes="11000011000" cont="1"/>
        <request index="6"  response="00000000000" foes="11000000110" cont="0"/>
        <request index="7"  response="00000000000" foes="10000000000" cont="0"/>
        <request index="8"  response="00000000000" foes="10000000100" cont="0"/>
        <request index="9"  response="00001111000" foes="00001111100" cont="1"/>
        <request index="10" response="00111111000" foes="00111111100" cont="0"/>
    </junction>
    <junction id="RE" type="dead_end" x="200.00" y="0.00" incLanes="R2_RE_0 R2_RE_1 R2_RE_2" intLanes="" shape="200.00,0.00 200.00,-6.70 200.00,0.00"/>
    <junction id="RW" type="dead_end" x="-200.00" y="0.00" incLanes="R1_RW_0 R1_RW_1 R1_RW_2" intLanes="" shape="-200.00,0.00 -200.00,6.70 -200.00,0.00"/>

    <junction id=":P1_12_0" type="internal" x="-60.18" y="93.18" incLanes=":P1_2_0 R1_P1_0" intLanes=":P1_4_0 :P1_5_0 :P1_6_0 :P1_7_0 :P1_10_0 :P1_11_0"/>
    <junction id=":P1_13_0" type="internal" x="-59.82" y="86.82" incLanes=":P1_8_0 Q1_P1_0" intLanes=":P1_0_0 :P1_1_0 :P1_4_0 :P1_5_0 :P1_10_0 :P1_11_0"/>
    <junction id=":P2_12_0" type="internal" x="59.82" y="93.18" incLanes=":P2_2_0 R2_P2_0" intLanes=":P2_4_0 :P2_5_0 :P2_6_0 :P2_7_0 :P2_10_0 :P2_11_0"/>
    <junction id=":P2_13_0" type="internal" x="60.18" y="86.82" incLanes=":P2_8_0 Q2_P2_0" intLanes=":P2_0_0 :P2_1_0 :P2_4_0 :P2_5_0 :P2_10_0 :P2_11_0"/>
    <junction id=":R1_10_0" type="internal" x="-57.21" y="3.51" incLanes=":R1_5_0 R2_R1_1" intLanes=":R1_3_0 :R1_4_0 :R1_9_0 :R1_c0_0"/>
    <junction id=":R1_11_0" type="internal" x="-62.22" y="-0.99" incLanes=":R1_9_0 R2_R1_1 R2_R1_2" intLanes=":R1_2_0 :R1_3_0 :R1_4_0 :R1_5_0 :R1_6_0"/>
    <junction id=":R2_10_0" type="internal" x="62.79" y="3.51" incLanes=":R2_5_0 RE_R2_1" intLanes=":R2_3_0 :R2_4_0 :R2_9_0 :R2_c0_0"/>
    <junction id=":R2_11_0" type="internal" x="57.78" y="-0.99" incLanes=":R2_9_0 RE_R2_1 RE_R2_2" intLanes=":R2_2_0 :R2_3_0 :R2_4_0 :R2_5_0 :R2_6_0"/>

    <connection from="P1_P2" to="P2_R2" fromLane="0" toLane="0" via=":P2_9_0" dir="r" state="m"/>
    <connection from="P1_P2" to="P2_PE" fromLane="0" toLane="0" via=":P2_10_0" dir="s" state="m"/>
    <connection from="P1_P2" to="P2_Q2" fromLane="0" toLane="0" via=":P2_11_0" dir="l" state="m"/>
    <connection from="P1_Q1" to="Q1_Q2" fromLane="0" toLane="0" via=":Q1_1_0" dir="r" state="M"/>
    <connection from="P1_R1" to="R1_RW" fromLane="0" toLane="1" via=":R1_0_0" dir="r" state="m"/>
    <connection from="P1_R1" to="R1_RW" fromLane="0" toLane="2" via=":R1_0_1" dir="r" state="m"/>
    <connection from="P1_R1" to="R1_R2" fromLane="0" toLane="2" via=":R1_2_0" dir="l" state="m"/>
    <connection from="P2_P1" to="P1_Q1" fromLane="0" toLane="0" via=":P1_3_0" dir="r" state="m"/>
    <connection from="P2_P1" to="P1_PW" fromLane="0" toLane="0" via=":P1_4_0" dir="s" state="m"/>
    <connection from="P2_P1" to="P1_R1" fromLane="0" toLane="0" via=":P1_5_0" dir="l" state="m"/>
    <connection from="P2_Q2" to="Q2_Q1" fromLane="0" toLane="0" via=":Q2_0_0" dir="l" state="M"/>
    <connection from="P2_R2" to="R2_R1" fromLane="0" toLane="1" via=":R2_0_0" dir="r" state="m"/>
    <connection from="P2_R2" to="R2_R1" fromLane="0" toLane="2" via=":R2_0_1" dir="r" state="m"/>
    <connection from="P2_R2" to="R2_RE" fromLane="0" toLane="2" via=":R2_2_0" dir="l" state="m"/>
    <connection from="PE_P2" to="P2_Q2" fromLane="0" toLane="0" via=":P2_3_0" dir="r" state="m"/>
    <connection from="PE_P2" to="P2_P1" fromLane="0" toLane="0" via=":P2_4_0" dir="s" state="m"/>
    <connection from="PE_P2" to="P2_R2" fromLane="0" toLane="0" via=":P2_5_0" dir="l" state="m"/>
    <connection from="PW_P1" to="P1_R1" fromLane="0" toLane="0" via=":P1_9_0" dir="r" state="m"/>
    <connection from="PW_P1" to="P1_P2" fromLane="0" toLane="0" via=":P1_10_0" dir="s" state="m"/>
    <connection from="PW_P1" to="P1_Q1" fromLane="0" toLane="0" via=":P1_11_0" dir="l" state="m"/>
    <connection from="Q1_P1" to="P1_PW" fromLane="0" toLane="0" via=":P1_0_0" dir="r" state="M"/>
    <connection from="Q1_P1" to="P1_R1" fromLane="0" toLane="0" via=":P1_1_0" dir="s" state="M"/>
    <connection from="Q1_P1" to="P1_P2" fromLane="0" toLane="0" via=":P1_2_0" dir="l" state="m"/>
    <connection from="Q1_Q2" to="Q2_P2" fromLane="0" toLane="0" via=":Q2_1_0" dir="r" state="M"/>
    <connection from="Q2_P2" to="P2_P1" fromLane="0" toLane="0" via=":P2_0_0" dir="r" state="M"/>
    <connection from="Q2_P2" to="P2_R2" fromLane="0" toLane="0" via=":P2_1_0" dir="s" state="M"/>
    <connection from="Q2_P2" to="P2_PE" fromLane="0" toLane="0" via=":P2_2_0" dir="l" state="m"/>
    <connection from="Q2_Q1" to="Q1_P1" fromLane="0" toLane="0" via=":Q1_0_0" dir="l" state="M"/>
    <connection from="R1_P1" to="P1_P2" fromLane="0" toLane="0" via=":P1_6_0" dir="r" state="M"/>
    <connection from="R1_P1" to="P1_Q1" fromLane="0" toLane="0" via=":P1_7_0" dir="s" state="M"/>
    <connection from="R1_P1" to="P1_PW" fromLane="0" toLane="0" via=":P1_8_0" dir="l" state="m"/>
    <connection from="R1_R2" to="R2_RE" fromLane="1" toLane="1" via=":R2_7_0" dir="s" state="M"/>
    <connection from="R1_R2" to="R2_RE" fromLane="2" toLane="2" via=":R2_7_1" dir="s" state="M"/>
    <connection from="R1_R2" to="R2_P2" fromLane="2" toLane="0" via=":R2_9_0" dir="l" state="m"/>
    <connection from="R2_P2" to="P2_PE" fromLane="0" toLane="0" via=":P2_6_0" dir="r" state="M"/>
    <connection from="R2_P2" to="P2_Q2" fromLane="0" toLane="0" via=":P2_7_0" dir="s" state="M"/>
    <connection from="R2_P2" to="P2_P1" fromLane="0" toLane="0" via=":P2_8_0" dir="l" state="m"/>
    <connection from="R2_R1" to="R1_P1" fromLane="1" toLane="0" via=":R1_3_0" dir="r" state="M"/>
    <connection from="R2_R1" to="R1_RW" fromLane="1" toLane="1" via=":R1_4_0" dir="s" state="M"/>
    <connection from="R2_R1" to="R1_P1" fromLane="2" toLane="0" via=":R1_5_0" dir="r" state="m"/>
    <connection from="R2_R1" to="R1_RW" fromLane="2" toLane="2" via=":R1_6_0" dir="s" state="M"/>
    <connection from="RE_R2" to="R2_P2" fromLane="1" toLane="0" via=":R2_3_0" dir="r" state="M"/>
    <connection from="RE_R2" to="R2_R1" fromLane="1" toLane="1" via=":R2_4_0" dir="s" state="M"/>
    <connection from="RE_R2" to="R2_P2" fromLane="2" toLane="0" via=":R2_5_0" dir="r" state="m"/>
    <connection from="RE_R2" to="R2_R1" fromLane="2" toLane="2" via=":R2_6_0" dir="s" state="M"/>
    <connection from="RW_R1" to="R1_R2" fromLane="1" toLane="1" via=":R1_7_0" dir="s" state="M"/>
    <connection from="RW_R1" to="R1_R2" fromLane="2" toLane="2" via=":R1_7_1" dir="s" state="M"/>
    <connection from="RW_R1" to="R1_P1" fromLane="2" toLane="0" via=":R1_9_0" dir="l" state="m"/>

    <connection from=":P1_0" to="P1_PW" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P1_1" to="P1_R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_2" to="P1_P2" fromLane="0" toLane="0" via=":P1_12_0" dir="l" state="m"/>
    <connection from=":P1_12" to="P1_P2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P1_3" to="P1_Q1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P1_4" to="P1_PW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_5" to="P1_R1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P1_6" to="P1_P2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P1_7" to="P1_Q1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_8" to="P1_PW" fromLane="0" toLane="0" via=":P1_13_0" dir="l" state="m"/>
    <connection from=":P1_13" to="P1_PW" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P1_9" to="P1_R1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P1_10" to="P1_P2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_11" to="P1_Q1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P2_0" to="P2_P1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P2_1" to="P2_R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_2" to="P2_PE" fromLane="0" toLane="0" via=":P2_12_0" dir="l" state="m"/>
    <connection from=":P2_12" to="P2_PE" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P2_3" to="P2_Q2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P2_4" to="P2_P1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_5" to="P2_R2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P2_6" to="P2_PE" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P2_7" to="P2_Q2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_8" to="P2_P1" fromLane="0" toLane="0" via=":P2_13_0" dir="l" state="m"/>
    <connection from=":P2_13" to="P2_P1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":P2_9" to="P2_R2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":P2_10" to="P2_PE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_11" to="P2_Q2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Q1_0" to="Q1_P1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Q1_1" to="Q1_Q2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":Q2_0" to="Q2_Q1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":Q2_1" to="Q2_P2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":R1_0" to="R1_RW" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":R1_0" to="R1_RW" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":R1_2" to="R1_R2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":R1_3" to="R1_P1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":R1_4" to="R1_RW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":R1_5" to="R1_P1" fromLane="0" toLane="0" via=":R1_10_0" dir="r" state="m"/>
    <connection from=":R1_10" to="R1_P1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":R1_6" to="R1_RW" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":R1_7" to="R1_R2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":R1_7" to="R1_R2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":R1_9" to="R1_P1" fromLane="0" toLane="0" via=":R1_11_0" dir="l" state="m"/>
    <connection from=":R1_11" to="R1_P1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":R2_0" to="R2_R1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":R2_0" to="R2_R1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":R2_2" to="R2_RE" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":R2_3" to="R2_P2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":R2_4" to="R2_R1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":R2_5" to="R2_P2" fromLane="0" toLane="0" via=":R2_10_0" dir="r" state="m"/>
    <connection from=":R2_10" to="R2_P2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":R2_6" to="R2_R1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":R2_7" to="R2_RE" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":R2_7" to="R2_RE" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":R2_9" to="R2_P2" fromLane="0" toLane="0" via=":R2_11_0" dir="l" state="m"/>
    <connection from=":R2_11" to="R2_P2" fromLane="0" toLane="0" dir="l" state="M"/>

    <connection from=":P1_w0" to="P1_Q1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_w0" to="P1_P2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_w0" to="P1_R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P1_w0" to="P1_PW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Q1_P1" to=":P1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P2_P1" to=":P1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R1_P1" to=":P1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="PW_P1" to=":P1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_w0" to="P2_Q2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_w0" to="P2_PE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_w0" to="P2_R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":P2_w0" to="P2_P1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Q2_P2" to=":P2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="PE_P2" to=":P2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R2_P2" to=":P2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P1_P2" to=":P2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":PE_w0" to="PE_P2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P2_PE" to=":PE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":PW_w0" to="PW_P1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P1_PW" to=":PW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q1_w0" to="Q1_Q2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q1_w0" to="Q1_P1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Q2_Q1" to=":Q1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P1_Q1" to=":Q1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q2_w0" to="Q2_P2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":Q2_w0" to="Q2_Q1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P2_Q2" to=":Q2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="Q1_Q2" to=":Q2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R1_c0" to=":R1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R1_w0" to="R1_RW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R1_w0" to="R1_P1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P1_R1" to=":R1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R2_R1" to=":R1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R1_w1" to=":R1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":R1_w1" to="R1_R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RW_R1" to=":R1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R2_c0" to=":R2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R2_w0" to="R2_R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R2_w0" to="R2_P2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="P2_R2" to=":R2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="RE_R2" to=":R2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":R2_w1" to=":R2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":R2_w1" to="R2_RE" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R1_R2" to=":R2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RE_w0" to="RE_R2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R2_RE" to=":RE_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":RW_w0" to="RW_R1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="R1_RW" to=":RW_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
