<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types Face Cloner Studio opens that Debian 12's shared-mime-info does not know:
     its own rig and take files (JSON with a double extension) and the PLY, OFF and OpenMesh
     meshes. OBJ (model/obj) and STL (model/stl) are already known. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-facecloner-rig">
    <comment>Face Cloner rig</comment>
    <comment xml:lang="ko">페이스 클로너 리그</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="x-office-drawing"/>
    <glob pattern="*.rig.json" weight="60"/>
  </mime-type>
  <mime-type type="application/x-facecloner-take">
    <comment>Face Cloner take</comment>
    <comment xml:lang="ko">페이스 클로너 테이크</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="video-x-generic"/>
    <glob pattern="*.take.json" weight="60"/>
  </mime-type>
  <mime-type type="model/x-ply">
    <comment>PLY 3D model</comment>
    <magic priority="50"><match type="string" value="ply\n" offset="0"/></magic>
    <glob pattern="*.ply"/>
  </mime-type>
  <mime-type type="model/x-off">
    <comment>OFF 3D model</comment>
    <glob pattern="*.off"/>
  </mime-type>
  <mime-type type="application/x-openmesh">
    <comment>OpenMesh model</comment>
    <glob pattern="*.om"/>
  </mime-type>
</mime-info>
