<?xml version="1.0" encoding="UTF-8"?>
<!-- An orbit: the camera circles the fandisk once in 48 frames while the light stays fixed
     in the world, so the shading moves over the part; hatched, a file per frame. -->
<inkline version="1">
  <mesh file="meshes/fandisk.off" fit="true"/>
  <camera eye="2.2,-2.6,1.9" target="0,0,0" up="0,0,1" fov="35"/>
  <light direction="-1,-2,2"/>
  <lines kinds="silhouette,border,crease" crease-angle="30"/>
  <hatch enabled="true"/>
  <animation frames="1-48" fps="24" orbit="360"/>
  <output size="512x512">
    <file pattern="inkline-out/orbit/fandisk-####.svg"/>
  </output>
</inkline>
