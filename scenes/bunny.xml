<?xml version="1.0"?>
<!-- The Stanford bunny alone, unlit (each surfel shows its material's diffuse colour): the
     quickest render of a scan, and the frame bde-view --camera-from shows. Its normals are
     estimated by bde-render (the file has none). -->
<scene>
  <camera p_x="-0.02" p_y="0.11" p_z="0.45" d_x="-0.02" d_y="0.11" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="30"/>
  <render width="320" height="240" illumination="unlit" output="../out/bunny_unlit.png"/>
  <object path="../data/bun_zipper.ply">
    <material diffuse="0.8 0.7 0.6"/>
  </object>
</scene>
