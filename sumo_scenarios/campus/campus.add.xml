<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <busStop id="bs_R" lane="R1_R2_2" startPos="40.00" endPos="60.00" lines="C1"/>
    <busStop id="bs_RE" lane="R2_RE_2" startPos="60.00" endPos="80.00" lines="C1"/>
</additional>
