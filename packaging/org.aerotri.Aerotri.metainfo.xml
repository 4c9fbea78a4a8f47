<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.aerotri.Aerotri</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>Aerotri</name>
  <summary>Aerial triangulation workstation</summary>
  <summary xml:lang="de">Arbeitsplatz für die Aerotriangulation</summary>
  <description>
    <p>Aerotri orients blocks of large aerial images. It uses the measured GPS/INS poses and a
    free DEM to select overlapping views and to guide feature matching, helps the operator place
    ground control and check points with projected suggestions, and runs a bundle adjustment
    whose accuracy report is backed by check points.</p>
  </description>
  <launchable type="desktop-id">org.aerotri.Aerotri.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Geography</category>
  </categories>
</component>
