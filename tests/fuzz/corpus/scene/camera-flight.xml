<?xml version="1.0" encoding="UTF-8"?>
<!-- A camera flight: keyframes for the eye, the target and the field of view, joined
     smoothly (Catmull-Rom), from a wide view of the cow to a close look at its head. -->
<inkline version="1">
  <mesh file="meshes/cow.off" fit="true"/>
  <camera eye="2.5,-2.5,1.8" target="0,0,0" up="0,0,1" fov="35"/>
  <animation frames="1-72" fps="24" interpolation="smooth">
    <camera-key frame="1" eye="2.5,-2.5,1.8" target="0,0,0" fov="35"/>
    <camera-key frame="36" eye="0.4,-2.2,0.9" target="0.1,0,0.05" fov="30"/>
    <camera-key frame="72" eye="-0.9,-1.1,0.5" target="-0.3,0,0.1" fov="25"/>
  </animation>
  <output size="512x512" name="inkline-out/camera-flight" formats="svg" animate="true"/>
</inkline>
