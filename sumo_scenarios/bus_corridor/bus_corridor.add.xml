<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <busStop id="bs_1" lane="A0_A1_2" startPos="100.00" endPos="120.00" lines="B1 B2"/>
    <busStop id="bs_2" lane="A1_A2_2" startPos="100.00" endPos="120.00" lines="B1 B2"/>
    <busStop id="bs_3" lane="A2_A3_2" startPos="100.00" endPos="120.00" lines="B1 B2"/>
    <busStop id="bs_4" lane="A3_A4_2" startPos="100.00" endPos="120.00" lines="B1 B2"/>
    <busStop id="bs_4r" lane="A4_A3_2" startPos="40.00" endPos="60.00" lines="B1 B2"/>
    <busStop id="bs_2r" lane="A2_A1_2" startPos="40.00" endPos="60.00" lines="B1 B2"/>
</additional>
