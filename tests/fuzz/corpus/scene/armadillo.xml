<?xml version="1.0" encoding="UTF-8"?>
<!-- armadillo: Y-up, standing; seen from the front (+Z), slightly from the right. -->
<inkline version="1">
  <mesh file="meshes/armadillo.off" fit="true"/>
  <camera eye="0.9,0.6,3.0" target="0,0,0" up="0,1,0" fov="35"/>
  <light direction="-1,2,1"/>
  <lines kinds="silhouette,border,crease" crease-angle="60"/>
  <output size="512x512" name="inkline-out/armadillo" formats="svg,pdf,png"/>
</inkline>
