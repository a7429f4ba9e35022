<?xml version="1.0" encoding="UTF-8"?>
<!-- cow: Y-up, body along X; a three-quarter view of its side (+Z). -->
<inkline version="1">
  <mesh file="meshes/cow.off" fit="true"/>
  <camera eye="1.6,0.9,2.6" target="0,0,0" up="0,1,0" fov="35"/>
  <light direction="-1,2,1"/>
  <lines kinds="silhouette,border,crease" crease-angle="60"/>
  <output size="512x512" name="inkline-out/cow" formats="svg,pdf,png"/>
</inkline>
