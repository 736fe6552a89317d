<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>fc::ui::Language</name>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::MainWindow</name>
    <message>
        <source>Could not open %1: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Face Cloner Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Face Cloner Studio&lt;/b&gt; %1&lt;br&gt;Rig 3D avatars and drive them with your own face.&lt;br&gt;BSD-3-Clause. Default avatar: public-domain photo (NASA), MediaPipe topology.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 — Face Cloner Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Face Cloner Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open Avatar…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a mesh: OBJ (with MTL texture), PLY, OFF, STL or OM</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Built-in Avatar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Astronaut Face (default)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Suzanne (monkey head)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Wireframe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Face Cloner Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear Recent Files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Avatar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Meshes (*.obj *.ply *.off *.stl *.om);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Still loading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current avatar is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No avatar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 vertices · %2 faces%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · untextured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · textured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
