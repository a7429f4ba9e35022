<?xml version="1.0" encoding="UTF-8"?>
<!-- A turntable: the triceratops turns once about its vertical axis (the camera's up) in 48
     frames, into one SVG that plays in a browser and one PDF with a page per frame. -->
<inkline version="1">
  <mesh file="meshes/triceratops.off" fit="true"/>
  <camera eye="1.6,0.8,1.6" target="0,0,0" up="0,1,0" fov="35"/>
  <light direction="0,2,2"/>
  <animation frames="1-48" fps="24" turntable="360"/>
  <output size="512x512" name="inkline-out/turntable" formats="svg,pdf" animate="true"/>
</inkline>
