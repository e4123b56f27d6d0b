<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <busStop id="bs_S" lane="S_rS_2" startPos="50.00" endPos="70.00" lines="L1"/>
    <busStop id="bs_E" lane="rE_E_2" startPos="60.00" endPos="80.00" lines="L1"/>
</additional>
