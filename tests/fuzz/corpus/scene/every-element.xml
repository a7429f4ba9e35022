<?xml version="1.0"?>
<!-- every element once -->
<inkline version="1">
  <mesh file="meshes/a.off" fit="true" style="wob">
    <scale v="2"/>
    <translate v="0, 0, 0.5"/>
    <rotate axis="0,0,1" deg="30"/>
  </mesh>
  <mesh file="/abs/b.obj">
    <matrix v="1 0 0 3  0 1 0 4  0 0 1 5  0 0 0 1"/>
  </mesh>
  <camera eye="1,2,3" target="0,0,1" up="0,0,1" fov="40" near="0.1" far="100"/>
  <light direction="0,0,1"/>
  <lines kinds="silhouette, crease" crease-angle="45" style="ink"/>
  <link mode="hybrid" angle="45" gap="2" merge-angle="1" absorb="1" smooth="0"/>
  <style name="wob" preset="ink" mode="centerline" wiggle-amplitude="1.5" flare="symmetric" taper="inside"/>
  <hatch enabled="true" density="1" min-length="4" steps="10" tolerance="24" wiggle="1"/>
  <animation frames="1-24" fps="24" turntable="360">
    <camera-key frame="1" eye="1,2,3" fov="40"/>
    <camera-key frame="24" eye="3,2,1"/>
    <light-key frame="1" direction="0,0,1"/>
    <mesh-key mesh="0" frame="1" rotate-axis="1,0,0" rotate="0"/>
    <mesh-key mesh="0" frame="24" rotate-axis="1,0,0" rotate="90" translate="0,0,0.2"/>
  </animation>
  <output size="640x480" id-scale="2" name="out/x" formats="svg,png">
    <file pattern="frames/f-####.pdf"/>
  </output>
</inkline>
