<?xml version="1.0" encoding="UTF-8"?>
<!-- The default scene: the triceratops (Z-up), seen from the front right, above. -->
<inkline version="1">
  <mesh file="meshes/triceratops.off" fit="true"/>
  <camera eye="2.5,-2.5,1.8" target="0,0,0" up="0,0,1" fov="35"/>
  <light direction="-1,1,2"/>
  <lines kinds="silhouette,border,crease" crease-angle="60"/>
  <output size="512x512" name="inkline-out/triceratops" formats="svg,pdf,png"/>
</inkline>
