<?xml version="1.0" encoding="UTF-8"?>
<!-- Mesh keyframes: the elephant tips forward onto its trunk and back, lifted as it turns
     (rotations interpolate as rotations), drawn with the ink style. -->
<inkline version="1">
  <mesh file="meshes/elephant.off" fit="true" style="ink"/>
  <camera eye="2.6,-2.4,1.2" target="0,0,0" up="0,1,0" fov="35"/>
  <animation frames="1-48" fps="24" interpolation="smooth">
    <mesh-key mesh="0" frame="1" rotate-axis="1,0,0" rotate="0" translate="0,0,0"/>
    <mesh-key mesh="0" frame="24" rotate-axis="1,0,0" rotate="25" translate="0,0.15,0"/>
    <mesh-key mesh="0" frame="48" rotate-axis="1,0,0" rotate="0" translate="0,0,0"/>
  </animation>
  <output size="512x512" name="inkline-out/mesh-keys" formats="svg" animate="true"/>
</inkline>
