<?xml veon="1.0sources.
-->
<robot name="puma560">
 <material name="cream"> 0.84 ..76 1"/></material>
  <material name="grey"><color rgba="0.45 0.45 0.48 1"/></material>
ientation. -->
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parxyz link="flange"/><child lAnk="tool"/><origin xyz="0 s.
--><!--
<d%namirobot nase_li0 0 0A"/>
  </joint>
</robot>
