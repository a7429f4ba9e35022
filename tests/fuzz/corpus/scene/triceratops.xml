<?xml version="1.0" encoding="UTF-8"?>
<!-- The default scene: the triceratops (Y-up in its file), standing, seen from the front
     right and above, lit from the viewer's upper left. -->
<inkline version="1">
  <mesh file="meshes/triceratops.off" fit="true"/>
  <camera eye="1.6,0.8,1.6" target="0,0,0" up="0,1,0" fov="35"/>
  <light direction="0,2,2"/>
  <lines kinds="silhouette,border,crease" crease-angle="60"/>
  <output size="512x512" name="inkline-out/triceratops" formats="svg,pdf,png"/>
</inkline>
