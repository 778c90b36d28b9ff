<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright Parallax developers -->
<component type="desktop-application">
  <id>org.parallax.Parallax</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Parallax</name>
  <summary>Viewer-centred 3-D visualisation workbench</summary>
  <description>
    <p>
      Parallax explores meshes, point clouds, volumes, motion-capture trials and scenes on the
      desktop, renders them viewer-centred and stereoscopic for monitors, workbenches and CAVEs,
      and renders headless from scripts through its command line and Python package.
    </p>
  </description>
  <launchable type="desktop-id">parallax.desktop</launchable>
  <url type="homepage">https://example.invalid/parallax</url>
  <developer_name>Parallax developers</developer_name>
  <categories>
    <category>Science</category>
    <category>Graphics</category>
  </categories>
  <provides>
    <binary>parallax</binary>
    <binary>parallax-gui</binary>
    <mediatype>application/x-parallax-scene</mediatype>
    <mediatype>application/x-c3d</mediatype>
    <mediatype>text/x-trc</mediatype>
    <mediatype>text/x-bvh</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12"/>
  </releases>
</component>
