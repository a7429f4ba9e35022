<?xml version="1.0" encoding="UTF-8"?>
<!-- Waves that deform from frame to frame, hatched (the pen-and-ink paper's Fig. 8(c)): a
     procedural wave surface, a sum of directional waves in the spirit of Tessendorf's, seen
     obliquely from above and lit from low at the front left, so that the slopes turned away
     from the light shade darker. Two seconds at 12 frames per second, a file per frame. -->
<inkline version="1">
  <mesh procedural="wave" size="2" cells="96" amplitude="0.04" wavelength="0.5"
        direction="75" waves="5" spread="35" period="1.5" seed="3"/>
  <camera eye="0,-2.2,1.3" target="0,-0.2,0" up="0,0,1" fov="38"/>
  <light direction="-1,-0.6,0.5"/>
  <hatch enabled="true"/>
  <animation frames="1-24" fps="12"/>
  <output size="640x400">
    <file pattern="inkline-out/waves/waves-####.svg"/>
  </output>
</inkline>
