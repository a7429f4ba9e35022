<?xml version="1.0" encoding="UTF-8"?>
<!-- bunny00 (the Stanford bunny): Y-up; from the front right. -->
<inkline version="1">
  <mesh file="meshes/bunny00.off" fit="true"/>
  <camera eye="1.2,0.8,2.8" target="0,0,0" up="0,1,0" fov="35"/>
  <light direction="-1,2,1"/>
  <lines kinds="silhouette,border,crease" crease-angle="60"/>
  <output size="512x512" name="inkline-out/bunny00" formats="svg,pdf,png"/>
</inkline>
