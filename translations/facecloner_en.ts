<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>fc::ui::AutoPlaceControl</name>
    <message>
        <source>Placing the feature points…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto-placement cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto-placement failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placed %1 of %2 points (facing %3); %4 to check.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto-place feature points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>auto %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Low confidence: check this point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placed automatically</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Auto-placement could not place it: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Auto-place</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Render the avatar from several views, find the face and its landmarks, and assign every feature point it is sure of (one undo step)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::AvatarLoader</name>
    <message>
        <source>Reading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::ClusterPanel</name>
    <message numerus="yes">
        <source>%1 %2 — %n vertices</source>
        <translation>
            <numerusform>%1 %2 — %n vertex</numerusform>
            <numerusform>%1 %2 — %n vertices</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vertices lie outside every region of influence</source>
        <translation>
            <numerusform>%n vertex lies outside every region of influence</numerusform>
            <numerusform>%n vertices lie outside every region of influence</numerusform>
        </translation>
    </message>
    <message>
        <source>Colour by:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clusters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Influence of selected cluster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>K-means</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Iterations:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample size (0 = all):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Influence radius (0 = none):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep centres on the feature points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Re-run K-means</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Brush</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Paint Selected Cluster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag on the mesh to move vertices into the selected cluster (Alt+drag orbits)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Radius:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::CorrespondencePanel</name>
    <message>
        <source>assigned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unassigned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optional</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a feature point, then click a vertex on the mesh to assign it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>MPEG-4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Mirror to Other Side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign the left/right partner of the selected point by reflecting its vertex across the face&apos;s symmetry plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;lear</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::FileBackup</name>
    <message>
        <source>cannot read the previous file (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write the backup %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::Language</name>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::LivePanel</name>
    <message>
        <source>Open Video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Synthetic demo (built-in)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera (none found)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image sequence (folder)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold still with a neutral face, then press: the next frames become the rest face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-detect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smoothing (One-Euro filter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Minimum cut-off (Hz):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower: steadier when still, more lag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed coefficient β:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Higher: less lag on fast motion</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expression gain:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mirror (avatar as in a mirror)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record (F7)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play Take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Take…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Take…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Images: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a video file or image folder over at its end (without re-calibrating)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::LiveSession</name>
    <message>
        <source>Live input stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This rig cannot drive the avatar: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The edited rig cannot drive the avatar: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The take was recorded with %1 feature points; this rig has %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera /dev/video%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Synthetic demo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No video file chosen: pick &quot;Video file…&quot; in Source.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No image folder chosen: pick &quot;Image sequence (folder)…&quot; in Source.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::LiveSourceView</name>
    <message>
        <source>%1 · %2
yaw %3°  pitch %4°  roll %5°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No live input.
Pick a source and press Start (F5).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::LiveWorkspace</name>
    <message>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrating: hold still with a neutral face…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Recorded %n frames</source>
        <translation>
            <numerusform>Recorded %n frame</numerusform>
            <numerusform>Recorded %n frames</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing recorded yet: press Record while live, or load a take.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 fps · %2 ms latency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing recorded yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Takes (*.take.json *.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved take %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Take</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Loaded take %1 (%n frames)</source>
        <translation>
            <numerusform>Loaded take %1 (%n frame)</numerusform>
            <numerusform>Loaded take %1 (%n frames)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 works while live: press Start (F5) first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording starts with the first live frame: press Start (F5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The take ended.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ended.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The take ended (%n frames).</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Start / Stop Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Calibrate Neutral Face</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Record Take</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live needs feature points on the avatar. In the Correspondences dock select a point, then click where it sits on the face; assign the 12 major points, then press Start (F5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This avatar has no feature points yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live (%1): looking for a face…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>▶ Playing take: frame %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>● REC %1:%2 · %n frames</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Live: %1 · pass %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Take in memory: %n frames (Play Take, Save Take…)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Frame %1 · %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>yaw %1° pitch %2° roll %3° · t (%4, %5, %6) mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Takes (*.take.json)</source>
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
    <message>
        <source>Could not open the rig %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rigs (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Configuration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — Face Cloner Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New Rig from Avatar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start a rig again from the avatar&apos;s landmarks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open R&amp;ig…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Rig &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export Configuration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import Configuration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rig has unsaved changes. Save them first?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not import %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The current rig is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The open document is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clustering %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opening %1 cancelled; the current avatar is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Autosaved (%1 ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Autosave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Off</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Every %n second(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Every %n minute(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>How long after a change the open rig is copied to %1 for recovery after a crash</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not save %1: %2. The file was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not export to %1: %2. The file was not changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover Unsaved Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recovered the rig autosaved at %1; save it to keep it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing the deformation of %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing the view of %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Configuration (a copy; the open rig stays as it is)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rig configuration (*.config.json *.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the rig you are editing (its file becomes this window&apos;s document; reopen it with Open Rig)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write a copy of the correspondences, clusters and widths, to import onto another copy of this avatar; the open rig and its file name stay as they are</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply an exported configuration to this avatar (one undo step); the avatar stays</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>New rig: %n feature point(s) placed from the avatar&apos;s landmarks.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>New rig: this avatar has no landmarks, so no point is placed yet — select a point in Correspondences and click the face.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rigs (*.rig.json *.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> · showing a %1-triangle preview of %2 triangles</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::RecoveryDialog</name>
    <message>
        <source>Recover Unsaved Rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Face Cloner Studio did not close normally.&lt;/b&gt;&lt;br&gt;A rig with changes that were never saved was kept automatically.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a new rig (never saved)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rig: %1
Avatar: %2
Last autosave: %3

Recover opens it with its changes; it stays unsaved until you save it.
Discard deletes the autosave. Later asks again at the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Recover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Later</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::RigAutosave</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The recovered autosave could not be moved to this session; it is kept in %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::RigDocument</name>
    <message>
        <source>The avatar&apos;s landmarks could not be used: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Still computing clusters; try again in a moment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clustering cancelled; the rig is unchanged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertex %1 already drives %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign %1 to vertex %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign %1 first, then mirror it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width rule: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width of cluster %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear manual width of cluster %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re-run K-means</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Paint %n vertices</source>
        <translation>
            <numerusform>Paint %n vertex</numerusform>
            <numerusform>Paint %n vertices</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>fc::ui::RigWorkspace</name>
    <message numerus="yes">
        <source>Preparing the deformation of %n vertices…</source>
        <translation>
            <numerusform>Preparing the deformation of %n vertex…</numerusform>
            <numerusform>Preparing the deformation of %n vertices…</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a cluster to paint with first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clusters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Widths</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The RBF system is ill-conditioned (condition number %1): widen the clusters or move feature points apart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2: click a vertex on the mesh to assign it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vertex %1 — select a feature point in the list to assign it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This avatar has no feature points yet.
Select a point in the Correspondences list, then click where it sits on the face.
Place the 12 major points (Mirror to Other Side places the partner); then Live can drive it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not placed yet: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a feature point or cluster to see its influence.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2) moves vertices %3 % of the face away</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Too wide: %1. Narrow these widths (or choose another rule) so each point moves only its own region.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Influence of %1: how far each vertex moves with it (scale: 0 = still, 1 = as far as the point).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> or </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Orbit the camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Middle drag, or Shift+left drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wheel, or right drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Assign the selected feature point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move a feature point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag its marker onto another vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paint the selected cluster (brush on)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left drag; Alt+drag orbits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Test pose (Widths dock)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a marker</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keys / mouse</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::TakeExportActions</name>
    <message>
        <source>Export Take As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the take for Blender, Unity, Unreal: glTF (.glb), PC2 point cache, BVH or ARKit CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stream to VMC Receiver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send the head and ARKit blendshapes of every frame over the VMC protocol (OSC/UDP)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VMC Receiver…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VMC → %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the name must end in .glb, .pc2, .bvh or .csv</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No avatar is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing recorded yet: record a take (F7) or load one first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>glTF 2.0 binary, morph targets + animation (*.glb)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PC2 point cache + rest OBJ (*.pc2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>BVH head motion (*.bvh)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ARKit blendshapes, Live Link Face CSV (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Take As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export cancelled: nothing written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VMC streaming stopped (%1 frames sent, %2 dropped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot stream to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Streaming to the VMC receiver at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VMC Receiver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Host and port of the receiver (VSeeFace, Warudo, VNyan…; default port 39539):</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>fc::ui::WidthPanel</name>
    <message>
        <source>Width rule:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How each cluster&apos;s Gaussian width σ is computed (see docs/width-rules.md)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cluster</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>σ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Manual width of the selected cluster:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use &amp;Rule Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset &amp;Pose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Test pose (drag a marker)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drag a feature marker in the view to deform the mesh through the rig</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
