<?xml version="1.0" encoding="UTF-8"?>
<!-- fandisk: a CAD part with sharp features, so creases matter (Z-up). -->
<inkline version="1">
  <mesh file="meshes/fandisk.off" fit="true"/>
  <camera eye="2.2,-2.6,1.9" target="0,0,0" up="0,0,1" fov="35"/>
  <light direction="-1,-2,2"/>
  <lines kinds="silhouette,border,crease" crease-angle="30"/>
  <output size="512x512" name="inkline-out/fandisk" formats="svg,pdf,png"/>
</inkline>
