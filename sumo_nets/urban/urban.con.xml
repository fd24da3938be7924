<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <!-- persons have priority on every crossing -->
    <crossing node="m" edges="j1_m m_j1" priority="1" width="3.0"/>
    <crossing node="j1" edges="w_j1 j1_w" priority="1" width="3.0"/>
    <crossing node="j1" edges="j1_m m_j1" priority="1" width="3.0"/>
    <crossing node="j2" edges="n2_j2 j2_n2" priority="1" width="3.0"/>
    <crossing node="j2" edges="s2_j2 j2_s2" priority="1" width="3.0"/>
</connections>
