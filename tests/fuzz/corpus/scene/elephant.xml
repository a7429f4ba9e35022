<?xml version="1.0" encoding="UTF-8"?>
<!-- elephant: Y-up; a three-quarter view from the front right. -->
<inkline version="1">
  <mesh file="meshes/elephant.off" fit="true"/>
  <camera eye="2.0,0.9,2.3" target="0,0,0" up="0,1,0" fov="35"/>
  <light direction="-1,2,1"/>
  <lines kinds="silhouette,border,crease" crease-angle="60"/>
  <output size="512x512" name="inkline-out/elephant" formats="svg,pdf,png"/>
</inkline>
