<?xml version="1.0" encoding="UTF-8"?>
<!-- MIME types Parallax opens (installed to share/mime/packages). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-parallax-scene">
    <comment>Parallax scene</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.parallax.json" weight="60"/>
  </mime-type>
  <mime-type type="application/x-c3d">
    <comment>C3D motion-capture data</comment>
    <glob pattern="*.c3d"/>
  </mime-type>
  <mime-type type="text/x-trc">
    <comment>TRC marker trajectories</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.trc"/>
  </mime-type>
  <mime-type type="text/x-bvh">
    <comment>BVH motion capture (Biovision hierarchy)</comment>
    <sub-class-of type="text/plain"/>
    <glob pattern="*.bvh"/>
  </mime-type>
</mime-info>
