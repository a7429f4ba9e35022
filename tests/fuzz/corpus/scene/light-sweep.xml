<?xml version="1.0" encoding="UTF-8"?>
<!-- A light sweeping over the armadillo from the left to the right, hatched: the model and
     the camera stay, the tone and so the hatching move. A file per frame. -->
<inkline version="1">
  <mesh file="meshes/armadillo.off" fit="true"/>
  <camera eye="0,-2.8,0.4" target="0,0,0" up="0,1,0" fov="35"/>
  <hatch enabled="true"/>
  <animation frames="1-24" fps="12" interpolation="linear">
    <light-key frame="1" direction="-2,0.5,1"/>
    <light-key frame="24" direction="2,0.5,1"/>
  </animation>
  <output size="512x512">
    <file pattern="inkline-out/light-sweep/armadillo-####.png"/>
  </output>
</inkline>
