<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <busStop id="bs_W" lane="W_C_2" startPos="60.00" endPos="80.00" lines="L1 L2"/>
    <busStop id="bs_E" lane="C_E_2" startPos="70.00" endPos="90.00" lines="L1 L2"/>
    <busStop id="bs_N" lane="C_N_2" startPos="70.00" endPos="90.00" lines="L1 L2"/>
</additional>
