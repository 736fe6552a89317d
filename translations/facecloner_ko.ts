<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ko_KR">
<context>
    <name>fc::ui::Language</name>
    <message>
        <source>System default</source>
        <translation>시스템 기본값</translation>
    </message>
</context>
<context>
    <name>fc::ui::MainWindow</name>
    <message>
        <source>Could not open %1: %2.</source>
        <translation>%1 파일을 열 수 없습니다: %2.</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>%1 파일을 열 수 없습니다: %2</translation>
    </message>
    <message>
        <source>About Face Cloner Studio</source>
        <translation>Face Cloner Studio 정보</translation>
    </message>
    <message>
        <source>&lt;b&gt;Face Cloner Studio&lt;/b&gt; %1&lt;br&gt;Rig 3D avatars and drive them with your own face.&lt;br&gt;BSD-3-Clause. Default avatar: public-domain photo (NASA), MediaPipe topology.</source>
        <translation>&lt;b&gt;Face Cloner Studio&lt;/b&gt; %1&lt;br&gt;3D 아바타를 리깅하고 자신의 얼굴로 움직이세요.&lt;br&gt;BSD-3-Clause. 기본 아바타: 퍼블릭 도메인 사진(NASA), MediaPipe 토폴로지.</translation>
    </message>
    <message>
        <source>%1 — Face Cloner Studio</source>
        <translation>%1 — Face Cloner Studio</translation>
    </message>
    <message>
        <source>Face Cloner Studio</source>
        <translation>Face Cloner Studio</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>파일(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open Avatar…</source>
        <translation>아바타 열기(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a mesh: OBJ (with MTL texture), PLY, OFF, STL or OM</source>
        <translation>메시 열기: OBJ(MTL 텍스처 포함), PLY, OFF, STL 또는 OM</translation>
    </message>
    <message>
        <source>Open &amp;Built-in Avatar</source>
        <translation>내장 아바타 열기(&amp;B)</translation>
    </message>
    <message>
        <source>&amp;Astronaut Face (default)</source>
        <translation>우주비행사 얼굴(기본)(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Suzanne (monkey head)</source>
        <translation>수잔(원숭이 머리)(&amp;S)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>최근 파일 열기(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>종료(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>보기(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Reset Camera</source>
        <translation>카메라 초기화(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Wireframe</source>
        <translation>와이어프레임(&amp;W)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>설정(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>언어(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>도움말(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About Face Cloner Studio</source>
        <translation>Face Cloner Studio 정보(&amp;A)</translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation>불러오는 중…</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(없음)</translation>
    </message>
    <message>
        <source>&amp;Clear Recent Files</source>
        <translation>최근 파일 목록 지우기(&amp;C)</translation>
    </message>
    <message>
        <source>System default</source>
        <translation>시스템 기본값</translation>
    </message>
    <message>
        <source>Open Avatar</source>
        <translation>아바타 열기</translation>
    </message>
    <message>
        <source>Meshes (*.obj *.ply *.off *.stl *.om);;All files (*)</source>
        <translation>메시 (*.obj *.ply *.off *.stl *.om);;모든 파일 (*)</translation>
    </message>
    <message>
        <source>Still loading %1…</source>
        <translation>아직 %1 파일을 불러오는 중입니다…</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>%1 불러오는 중…</translation>
    </message>
    <message>
        <source>The current avatar is kept.</source>
        <translation>현재 아바타는 그대로 유지됩니다.</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>%1 열림</translation>
    </message>
    <message>
        <source>No avatar</source>
        <translation>아바타 없음</translation>
    </message>
    <message>
        <source>%1 vertices · %2 faces%3</source>
        <translation>정점 %1개 · 면 %2개%3</translation>
    </message>
    <message>
        <source> · untextured</source>
        <translation> · 텍스처 없음</translation>
    </message>
    <message>
        <source> · textured</source>
        <translation> · 텍스처 있음</translation>
    </message>
</context>
</TS>
