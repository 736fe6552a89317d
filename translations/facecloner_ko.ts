<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ko_KR">
<context>
    <name>fc::ui::AutoPlaceControl</name>
    <message>
        <source>Placing the feature points…</source>
        <translation>특징점을 배치하는 중…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
    <message>
        <source>Auto-placement cancelled.</source>
        <translation>자동 배치를 취소했습니다.</translation>
    </message>
    <message>
        <source>Auto-placement failed: %1</source>
        <translation>자동 배치 실패: %1</translation>
    </message>
    <message>
        <source>Placed %1 of %2 points (facing %3); %4 to check.</source>
        <translation>점 %2개 중 %1개를 배치했습니다(정면 %3). 확인할 점 %4개.</translation>
    </message>
    <message>
        <source>Auto-place feature points</source>
        <translation>특징점 자동 배치</translation>
    </message>
    <message>
        <source>auto %1</source>
        <translation>자동 %1</translation>
    </message>
    <message>
        <source>Low confidence: check this point</source>
        <translation>신뢰도 낮음: 이 점을 확인하세요</translation>
    </message>
    <message>
        <source>Placed automatically</source>
        <translation>자동으로 배치됨</translation>
    </message>
    <message>
        <source>Auto-placement could not place it: %1</source>
        <translation>자동 배치가 이 점을 배치하지 못했습니다: %1</translation>
    </message>
    <message>
        <source>&amp;Auto-place</source>
        <translation>자동 배치(&amp;A)</translation>
    </message>
    <message>
        <source>Render the avatar from several views, find the face and its landmarks, and assign every feature point it is sure of (one undo step)</source>
        <translation>아바타를 여러 방향에서 렌더링하고 얼굴과 랜드마크를 찾아, 확실한 특징점을 모두 지정합니다(실행 취소 한 번)</translation>
    </message>
</context>
<context>
    <name>fc::ui::AvatarLoader</name>
    <message>
        <source>Reading %1…</source>
        <translation>%1 읽는 중…</translation>
    </message>
    <message>
        <source>Opening</source>
        <translation>여는 중</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
</context>
<context>
    <name>fc::ui::ClusterPanel</name>
    <message numerus="yes">
        <source>%1 %2 — %n vertices</source>
        <translation>
            <numerusform>%1 %2 — 정점 %n개</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n vertices lie outside every region of influence</source>
        <translation>
            <numerusform>정점 %n개가 어느 영향 영역에도 속하지 않습니다</numerusform>
        </translation>
    </message>
    <message>
        <source>Colour by:</source>
        <translation>색상 기준:</translation>
    </message>
    <message>
        <source>Texture</source>
        <translation>텍스처</translation>
    </message>
    <message>
        <source>Clusters</source>
        <translation>클러스터</translation>
    </message>
    <message>
        <source>Influence of selected cluster</source>
        <translation>선택한 클러스터의 영향</translation>
    </message>
    <message>
        <source>K-means</source>
        <translation>K-평균</translation>
    </message>
    <message>
        <source>Iterations:</source>
        <translation>반복 횟수:</translation>
    </message>
    <message>
        <source>Sample size (0 = all):</source>
        <translation>표본 크기 (0 = 전체):</translation>
    </message>
    <message>
        <source>Influence radius (0 = none):</source>
        <translation>영향 반경 (0 = 제한 없음):</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>시드:</translation>
    </message>
    <message>
        <source>Keep centres on the feature points</source>
        <translation>중심을 특징점에 고정</translation>
    </message>
    <message>
        <source>&amp;Re-run K-means</source>
        <translation>K-평균 다시 실행(&amp;R)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>브러시</translation>
    </message>
    <message>
        <source>&amp;Paint Selected Cluster</source>
        <translation>선택한 클러스터 칠하기(&amp;P)</translation>
    </message>
    <message>
        <source>Drag on the mesh to move vertices into the selected cluster (Alt+drag orbits)</source>
        <translation>메시 위를 드래그하여 정점을 선택한 클러스터로 옮깁니다 (Alt+드래그는 회전)</translation>
    </message>
    <message>
        <source>Radius:</source>
        <translation>반경:</translation>
    </message>
</context>
<context>
    <name>fc::ui::CorrespondencePanel</name>
    <message>
        <source>assigned</source>
        <translation>지정됨</translation>
    </message>
    <message>
        <source>unassigned</source>
        <translation>미지정</translation>
    </message>
    <message>
        <source>optional</source>
        <translation>선택 사항</translation>
    </message>
    <message>
        <source>Select a feature point, then click a vertex on the mesh to assign it.</source>
        <translation>특징점을 선택한 뒤 메시의 정점을 클릭하여 지정하세요.</translation>
    </message>
    <message>
        <source>MPEG-4</source>
        <translation>MPEG-4</translation>
    </message>
    <message>
        <source>Feature</source>
        <translation>특징점</translation>
    </message>
    <message>
        <source>Vertex</source>
        <translation>정점</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>상태</translation>
    </message>
    <message>
        <source>&amp;Mirror to Other Side</source>
        <translation>반대쪽으로 대칭 복사(&amp;M)</translation>
    </message>
    <message>
        <source>Assign the left/right partner of the selected point by reflecting its vertex across the face&apos;s symmetry plane</source>
        <translation>선택한 점의 정점을 얼굴 대칭면에 반사하여 좌우 짝 특징점을 지정합니다</translation>
    </message>
    <message>
        <source>C&amp;lear</source>
        <translation>지우기(&amp;L)</translation>
    </message>
</context>
<context>
    <name>fc::ui::FileBackup</name>
    <message>
        <source>cannot read the previous file (%1)</source>
        <translation>이전 파일을 읽을 수 없습니다 (%1)</translation>
    </message>
    <message>
        <source>cannot write the backup %1 (%2)</source>
        <translation>백업 파일 %1을(를) 쓸 수 없습니다 (%2)</translation>
    </message>
</context>
<context>
    <name>fc::ui::Language</name>
    <message>
        <source>System default</source>
        <translation>시스템 기본값</translation>
    </message>
</context>
<context>
    <name>fc::ui::LivePanel</name>
    <message>
        <source>Open Video</source>
        <translation>동영상 열기</translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</source>
        <translation>동영상 (*.avi *.mp4 *.mkv *.mov *.webm);;모든 파일 (*)</translation>
    </message>
    <message>
        <source>Image Folder</source>
        <translation>이미지 폴더</translation>
    </message>
    <message>
        <source>Synthetic demo (built-in)</source>
        <translation>합성 데모 (내장)</translation>
    </message>
    <message>
        <source>Camera %1</source>
        <translation>카메라 %1</translation>
    </message>
    <message>
        <source>Camera (none found)</source>
        <translation>카메라 (찾을 수 없음)</translation>
    </message>
    <message>
        <source>Video file…</source>
        <translation>동영상 파일…</translation>
    </message>
    <message>
        <source>Image sequence (folder)…</source>
        <translation>이미지 시퀀스 (폴더)…</translation>
    </message>
    <message>
        <source>Stop (F5)</source>
        <translation>중지 (F5)</translation>
    </message>
    <message>
        <source>Start (F5)</source>
        <translation>시작 (F5)</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>입력:</translation>
    </message>
    <message>
        <source>Calibrate (F6)</source>
        <translation>보정 (F6)</translation>
    </message>
    <message>
        <source>Hold still with a neutral face, then press: the next frames become the rest face</source>
        <translation>무표정으로 가만히 있은 뒤 누르세요: 이어지는 프레임이 기본 얼굴이 됩니다</translation>
    </message>
    <message>
        <source>Re-detect</source>
        <translation>다시 검출</translation>
    </message>
    <message>
        <source>Smoothing (One-Euro filter)</source>
        <translation>떨림 보정 (One-Euro 필터)</translation>
    </message>
    <message>
        <source>Minimum cut-off (Hz):</source>
        <translation>최소 차단 주파수 (Hz):</translation>
    </message>
    <message>
        <source>Lower: steadier when still, more lag</source>
        <translation>낮을수록: 정지 시 안정적, 지연 증가</translation>
    </message>
    <message>
        <source>Speed coefficient β:</source>
        <translation>속도 계수 β:</translation>
    </message>
    <message>
        <source>Higher: less lag on fast motion</source>
        <translation>높을수록: 빠른 움직임에서 지연 감소</translation>
    </message>
    <message>
        <source>Expression gain:</source>
        <translation>표정 증폭:</translation>
    </message>
    <message>
        <source>Mirror (avatar as in a mirror)</source>
        <translation>좌우 반전 (거울처럼)</translation>
    </message>
    <message>
        <source>Record (F7)</source>
        <translation>녹화 (F7)</translation>
    </message>
    <message>
        <source>Play Take</source>
        <translation>테이크 재생</translation>
    </message>
    <message>
        <source>Save Take…</source>
        <translation>테이크 저장…</translation>
    </message>
    <message>
        <source>Load Take…</source>
        <translation>테이크 불러오기…</translation>
    </message>
    <message>
        <source>Video: %1</source>
        <translation>동영상: %1</translation>
    </message>
    <message>
        <source>Images: %1</source>
        <translation>이미지: %1</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>반복</translation>
    </message>
    <message>
        <source>Start a video file or image folder over at its end (without re-calibrating)</source>
        <translation>동영상 파일이나 이미지 폴더가 끝나면 처음부터 다시 재생합니다 (다시 보정하지 않음)</translation>
    </message>
</context>
<context>
    <name>fc::ui::LiveSession</name>
    <message>
        <source>Live input stopped: %1</source>
        <translation>실시간 입력이 멈췄습니다: %1</translation>
    </message>
    <message>
        <source>This rig cannot drive the avatar: %1</source>
        <translation>이 리그로는 아바타를 움직일 수 없습니다: %1</translation>
    </message>
    <message>
        <source>The edited rig cannot drive the avatar: %1</source>
        <translation>수정한 리그로는 아바타를 움직일 수 없습니다: %1</translation>
    </message>
    <message>
        <source>The take was recorded with %1 feature points; this rig has %2.</source>
        <translation>테이크는 특징점 %1개로 녹화되었지만 이 리그에는 %2개가 있습니다.</translation>
    </message>
    <message>
        <source>Camera /dev/video%1</source>
        <translation>카메라 /dev/video%1</translation>
    </message>
    <message>
        <source>Synthetic demo</source>
        <translation>합성 데모</translation>
    </message>
    <message>
        <source>No video file chosen: pick &quot;Video file…&quot; in Source.</source>
        <translation>동영상 파일을 고르지 않았습니다: 입력에서 &quot;동영상 파일…&quot;을 고르세요.</translation>
    </message>
    <message>
        <source>No image folder chosen: pick &quot;Image sequence (folder)…&quot; in Source.</source>
        <translation>이미지 폴더를 고르지 않았습니다: 입력에서 &quot;이미지 시퀀스 (폴더)…&quot;를 고르세요.</translation>
    </message>
</context>
<context>
    <name>fc::ui::LiveSourceView</name>
    <message>
        <source>%1 · %2
yaw %3°  pitch %4°  roll %5°</source>
        <translation>%1 · %2
요 %3°  피치 %4°  롤 %5°</translation>
    </message>
    <message>
        <source>No live input.
Pick a source and press Start (F5).</source>
        <translation>실시간 입력 없음.
입력을 고른 뒤 시작(F5)을 누르세요.</translation>
    </message>
</context>
<context>
    <name>fc::ui::LiveWorkspace</name>
    <message>
        <source>Live</source>
        <translation>실시간</translation>
    </message>
    <message>
        <source>Calibrating: hold still with a neutral face…</source>
        <translation>보정 중: 무표정으로 가만히 있으세요…</translation>
    </message>
    <message numerus="yes">
        <source>Recorded %n frames</source>
        <translation>
            <numerusform>프레임 %n개 녹화됨</numerusform>
        </translation>
    </message>
    <message>
        <source>Nothing recorded yet: press Record while live, or load a take.</source>
        <translation>아직 녹화된 것이 없습니다: 실시간 중에 녹화를 누르거나 테이크를 불러오세요.</translation>
    </message>
    <message>
        <source>%1 fps · %2 ms latency</source>
        <translation>%1 fps · 지연 %2 ms</translation>
    </message>
    <message>
        <source>Nothing recorded yet.</source>
        <translation>아직 녹화된 것이 없습니다.</translation>
    </message>
    <message>
        <source>Save Take</source>
        <translation>테이크 저장</translation>
    </message>
    <message>
        <source>Takes (*.take.json *.json)</source>
        <translation>테이크 (*.take.json *.json)</translation>
    </message>
    <message>
        <source>Saved take %1</source>
        <translation>테이크 %1 저장됨</translation>
    </message>
    <message>
        <source>Load Take</source>
        <translation>테이크 불러오기</translation>
    </message>
    <message numerus="yes">
        <source>Loaded take %1 (%n frames)</source>
        <translation>
            <numerusform>테이크 %1 불러옴 (프레임 %n개)</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 works while live: press Start (F5) first.</source>
        <translation>%1은(는) 실시간 중에만 됩니다: 먼저 시작(F5)을 누르세요.</translation>
    </message>
    <message>
        <source>Recording starts with the first live frame: press Start (F5).</source>
        <translation>녹화는 첫 실시간 프레임부터 시작됩니다: 시작(F5)을 누르세요.</translation>
    </message>
    <message>
        <source>Live stopped.</source>
        <translation>실시간이 멈췄습니다.</translation>
    </message>
    <message>
        <source>The take ended.</source>
        <translation>테이크가 끝났습니다.</translation>
    </message>
    <message>
        <source>%1 ended.</source>
        <translation>%1이(가) 끝났습니다.</translation>
    </message>
    <message numerus="yes">
        <source>The take ended (%n frames).</source>
        <translation>
            <numerusform>테이크가 끝났습니다 (프레임 %n개).</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Start / Stop Live</source>
        <translation>실시간 시작 / 중지(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Calibrate Neutral Face</source>
        <translation>무표정 얼굴 보정(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Record Take</source>
        <translation>테이크 녹화(&amp;R)</translation>
    </message>
    <message>
        <source>Live needs feature points on the avatar. In the Correspondences dock select a point, then click where it sits on the face; assign the 12 major points, then press Start (F5).</source>
        <translation>실시간에는 아바타의 특징점이 필요합니다. 대응점 창에서 점을 고른 뒤 얼굴에서 그 위치를 클릭하세요. 주요 점 12개를 지정한 뒤 시작(F5)을 누르세요.</translation>
    </message>
    <message>
        <source>This avatar has no feature points yet.</source>
        <translation>이 아바타에는 아직 특징점이 없습니다.</translation>
    </message>
    <message>
        <source>Live (%1): looking for a face…</source>
        <translation>실시간 (%1): 얼굴을 찾는 중…</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>중지됨.</translation>
    </message>
    <message>
        <source>▶ Playing take: frame %1 of %2</source>
        <translation>▶ 테이크 재생 중: 프레임 %2개 중 %1</translation>
    </message>
    <message numerus="yes">
        <source>● REC %1:%2 · %n frames</source>
        <translation>
            <numerusform>● 녹화 %1:%2 · 프레임 %n개</numerusform>
        </translation>
    </message>
    <message>
        <source>Live: %1 · pass %2</source>
        <translation>실시간: %1 · %2회째</translation>
    </message>
    <message>
        <source>Live: %1</source>
        <translation>실시간: %1</translation>
    </message>
    <message numerus="yes">
        <source>Take in memory: %n frames (Play Take, Save Take…)</source>
        <translation>
            <numerusform>메모리의 테이크: 프레임 %n개 (테이크 재생, 테이크 저장…)</numerusform>
        </translation>
    </message>
    <message>
        <source>Frame %1 · %2</source>
        <translation>프레임 %1 · %2</translation>
    </message>
    <message>
        <source>yaw %1° pitch %2° roll %3° · t (%4, %5, %6) mm</source>
        <translation>요 %1° 피치 %2° 롤 %3° · t (%4, %5, %6) mm</translation>
    </message>
    <message>
        <source>Takes (*.take.json)</source>
        <translation>테이크 (*.take.json)</translation>
    </message>
</context>
<context>
    <name>fc::ui::MainWindow</name>
    <message>
        <source>Preparing the deformation of %1…</source>
        <translation>%1 변형 준비 중…</translation>
    </message>
    <message>
        <source>Preparing the view of %1…</source>
        <translation>%1 보기 준비 중…</translation>
    </message>
    <message>
        <source> · showing a %1-triangle preview of %2 triangles</source>
        <translation> · 삼각형 %2개 중 %1개로 된 미리보기 표시 중</translation>
    </message>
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
    <message>
        <source>Could not open the rig %1: %2</source>
        <translation>리그 %1을(를) 열 수 없습니다: %2</translation>
    </message>
    <message>
        <source>Open Rig</source>
        <translation>리그 열기</translation>
    </message>
    <message>
        <source>Rigs (*.json);;All files (*)</source>
        <translation>리그 (*.json);;모든 파일 (*)</translation>
    </message>
    <message>
        <source>Export Configuration</source>
        <translation>구성 내보내기</translation>
    </message>
    <message>
        <source>Import Configuration</source>
        <translation>구성 가져오기</translation>
    </message>
    <message>
        <source>%1[*] — Face Cloner Studio</source>
        <translation>%1[*] — Face Cloner Studio</translation>
    </message>
    <message>
        <source>&amp;New Rig from Avatar</source>
        <translation>아바타에서 새 리그(&amp;N)</translation>
    </message>
    <message>
        <source>Start a rig again from the avatar&apos;s landmarks</source>
        <translation>아바타의 랜드마크로 리그를 새로 시작합니다</translation>
    </message>
    <message>
        <source>Open R&amp;ig…</source>
        <translation>리그 열기(&amp;I)…</translation>
    </message>
    <message>
        <source>&amp;Save Rig</source>
        <translation>리그 저장(&amp;S)</translation>
    </message>
    <message>
        <source>Save Rig &amp;As…</source>
        <translation>다른 이름으로 리그 저장(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;Export Configuration…</source>
        <translation>구성 내보내기(&amp;E)…</translation>
    </message>
    <message>
        <source>&amp;Import Configuration…</source>
        <translation>구성 가져오기(&amp;I)…</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>편집(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>실행 취소(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>다시 실행(&amp;R)</translation>
    </message>
    <message>
        <source>Unsaved Rig</source>
        <translation>저장되지 않은 리그</translation>
    </message>
    <message>
        <source>The rig has unsaved changes. Save them first?</source>
        <translation>리그에 저장되지 않은 변경 사항이 있습니다. 먼저 저장할까요?</translation>
    </message>
    <message>
        <source>Save Rig</source>
        <translation>리그 저장</translation>
    </message>
    <message>
        <source>Could not save %1: %2</source>
        <translation>%1을(를) 저장할 수 없습니다: %2</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 저장됨</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 내보냄</translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation>%1 가져오기</translation>
    </message>
    <message>
        <source>Could not import %1: %2</source>
        <translation>%1을(를) 가져올 수 없습니다: %2</translation>
    </message>
    <message>
        <source>The current rig is kept.</source>
        <translation>현재 리그는 그대로 유지됩니다.</translation>
    </message>
    <message>
        <source>The open document is kept.</source>
        <translation>열린 문서는 그대로 유지됩니다.</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>실시간</translation>
    </message>
    <message>
        <source>Clustering %1…</source>
        <translation>%1 클러스터링 중…</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 읽는 중…</translation>
    </message>
    <message>
        <source>Opening %1 cancelled; the current avatar is kept.</source>
        <translation>%1 열기를 취소했습니다. 현재 아바타를 유지합니다.</translation>
    </message>
    <message>
        <source>Autosaved (%1 ms)</source>
        <translation>자동 저장됨 (%1 ms)</translation>
    </message>
    <message>
        <source>&amp;Autosave</source>
        <translation>자동 저장(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Off</source>
        <translation>끄기(&amp;O)</translation>
    </message>
    <message numerus="yes">
        <source>Every %n second(s)</source>
        <translation>
            <numerusform>%n초마다</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Every %n minute(s)</source>
        <translation>
            <numerusform>%n분마다</numerusform>
        </translation>
    </message>
    <message>
        <source>How long after a change the open rig is copied to %1 for recovery after a crash</source>
        <translation>변경 후 얼마 뒤에 열린 리그를 %1에 복사해 둘지 정합니다 (비정상 종료 후 복구용)</translation>
    </message>
    <message>
        <source>Could not save %1: %2. The file was not changed.</source>
        <translation>%1을(를) 저장할 수 없습니다: %2. 파일은 바뀌지 않았습니다.</translation>
    </message>
    <message>
        <source>Could not export to %1: %2. The file was not changed.</source>
        <translation>%1(으)로 내보낼 수 없습니다: %2. 파일은 바뀌지 않았습니다.</translation>
    </message>
    <message>
        <source>Recover Unsaved Rig</source>
        <translation>저장하지 않은 리그 복구</translation>
    </message>
    <message>
        <source>Recovered the rig autosaved at %1; save it to keep it.</source>
        <translation>%1에 자동 저장된 리그를 복구했습니다. 유지하려면 저장하세요.</translation>
    </message>
    <message>
        <source>Export Configuration (a copy; the open rig stays as it is)</source>
        <translation>구성 내보내기 (사본; 열린 리그는 그대로)</translation>
    </message>
    <message>
        <source>Rig configuration (*.config.json *.json)</source>
        <translation>리그 구성 (*.config.json *.json)</translation>
    </message>
    <message>
        <source>Save the rig you are editing (its file becomes this window&apos;s document; reopen it with Open Rig)</source>
        <translation>편집 중인 리그를 저장합니다 (그 파일이 이 창의 문서가 되며, 리그 열기로 다시 엽니다)</translation>
    </message>
    <message>
        <source>Write a copy of the correspondences, clusters and widths, to import onto another copy of this avatar; the open rig and its file name stay as they are</source>
        <translation>대응점, 클러스터, 폭의 사본을 씁니다. 이 아바타의 다른 사본에 가져올 수 있으며, 열린 리그와 파일 이름은 그대로입니다</translation>
    </message>
    <message>
        <source>Apply an exported configuration to this avatar (one undo step); the avatar stays</source>
        <translation>내보낸 구성을 이 아바타에 적용합니다 (실행 취소 한 번). 아바타는 그대로입니다</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>단축키(&amp;K)</translation>
    </message>
    <message>
        <source>&amp;Live</source>
        <translation>실시간(&amp;L)</translation>
    </message>
    <message numerus="yes">
        <source>New rig: %n feature point(s) placed from the avatar&apos;s landmarks.</source>
        <translation>
            <numerusform>새 리그: 아바타의 랜드마크로 특징점 %n개를 배치했습니다.</numerusform>
        </translation>
    </message>
    <message>
        <source>New rig: this avatar has no landmarks, so no point is placed yet — select a point in Correspondences and click the face.</source>
        <translation>새 리그: 이 아바타에는 랜드마크가 없어 아직 배치된 점이 없습니다 — 대응점에서 점을 고르고 얼굴을 클릭하세요.</translation>
    </message>
    <message>
        <source>Rigs (*.rig.json *.json)</source>
        <translation>리그 (*.rig.json *.json)</translation>
    </message>
</context>
<context>
    <name>fc::ui::RecoveryDialog</name>
    <message>
        <source>Recover Unsaved Rig</source>
        <translation>저장하지 않은 리그 복구</translation>
    </message>
    <message>
        <source>&lt;b&gt;Face Cloner Studio did not close normally.&lt;/b&gt;&lt;br&gt;A rig with changes that were never saved was kept automatically.</source>
        <translation>&lt;b&gt;Face Cloner Studio가 정상적으로 종료되지 않았습니다.&lt;/b&gt;&lt;br&gt;저장하지 않은 변경 사항이 있는 리그가 자동으로 보관되어 있습니다.</translation>
    </message>
    <message>
        <source>a new rig (never saved)</source>
        <translation>새 리그 (저장한 적 없음)</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>알 수 없음</translation>
    </message>
    <message>
        <source>Rig: %1
Avatar: %2
Last autosave: %3

Recover opens it with its changes; it stays unsaved until you save it.
Discard deletes the autosave. Later asks again at the next start.</source>
        <translation>리그: %1
아바타: %2
마지막 자동 저장: %3

복구하면 변경 사항과 함께 열립니다. 저장할 때까지는 저장되지 않은 상태로 남습니다.
버리기는 자동 저장 파일을 지웁니다. 나중에를 누르면 다음에 시작할 때 다시 묻습니다.</translation>
    </message>
    <message>
        <source>&amp;Recover</source>
        <translation>복구(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Discard</source>
        <translation>버리기(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Later</source>
        <translation>나중에(&amp;L)</translation>
    </message>
</context>
<context>
    <name>fc::ui::RigAutosave</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation>자동 저장 실패: %1</translation>
    </message>
    <message>
        <source>The recovered autosave could not be moved to this session; it is kept in %1.</source>
        <translation>복구한 자동 저장 파일을 이 세션으로 옮길 수 없습니다. %1에 그대로 남아 있습니다.</translation>
    </message>
</context>
<context>
    <name>fc::ui::RigDocument</name>
    <message>
        <source>The avatar&apos;s landmarks could not be used: %1</source>
        <translation>아바타의 랜드마크를 사용할 수 없습니다: %1</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 실패: %2</translation>
    </message>
    <message>
        <source>Still computing clusters; try again in a moment.</source>
        <translation>아직 클러스터를 계산 중입니다. 잠시 후 다시 시도하세요.</translation>
    </message>
    <message>
        <source>Clustering cancelled; the rig is unchanged.</source>
        <translation>클러스터링이 취소되었습니다. 리그는 바뀌지 않았습니다.</translation>
    </message>
    <message>
        <source>Vertex %1 already drives %2.</source>
        <translation>정점 %1은(는) 이미 %2에 쓰이고 있습니다.</translation>
    </message>
    <message>
        <source>Assign %1 to vertex %2</source>
        <translation>%1을(를) 정점 %2에 지정</translation>
    </message>
    <message>
        <source>Clear %1</source>
        <translation>%1 지우기</translation>
    </message>
    <message>
        <source>Assign %1 first, then mirror it.</source>
        <translation>먼저 %1을(를) 지정한 뒤 대칭 복사하세요.</translation>
    </message>
    <message>
        <source>Width rule: %1</source>
        <translation>폭 규칙: %1</translation>
    </message>
    <message>
        <source>Width of cluster %1</source>
        <translation>클러스터 %1의 폭</translation>
    </message>
    <message>
        <source>Clear manual width of cluster %1</source>
        <translation>클러스터 %1의 수동 폭 지우기</translation>
    </message>
    <message>
        <source>Re-run K-means</source>
        <translation>K-평균 다시 실행</translation>
    </message>
    <message numerus="yes">
        <source>Paint %n vertices</source>
        <translation>
            <numerusform>정점 %n개 칠하기</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>fc::ui::RigWorkspace</name>
    <message numerus="yes">
        <source>Preparing the deformation of %n vertices…</source>
        <translation>
            <numerusform>정점 %n개의 변형 준비 중…</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a cluster to paint with first.</source>
        <translation>먼저 칠할 클러스터를 선택하세요.</translation>
    </message>
    <message>
        <source>Correspondences</source>
        <translation>대응점</translation>
    </message>
    <message>
        <source>Clusters</source>
        <translation>클러스터</translation>
    </message>
    <message>
        <source>Widths</source>
        <translation>폭</translation>
    </message>
    <message>
        <source>The RBF system is ill-conditioned (condition number %1): widen the clusters or move feature points apart.</source>
        <translation>RBF 연립방정식의 조건이 나쁩니다 (조건수 %1): 클러스터 폭을 넓히거나 특징점 간격을 넓히세요.</translation>
    </message>
    <message>
        <source>%1 %2: click a vertex on the mesh to assign it.</source>
        <translation>%1 %2: 메시의 정점을 클릭하여 지정하세요.</translation>
    </message>
    <message>
        <source>Vertex %1 — select a feature point in the list to assign it.</source>
        <translation>정점 %1 — 지정하려면 목록에서 특징점을 선택하세요.</translation>
    </message>
    <message>
        <source>This avatar has no feature points yet.
Select a point in the Correspondences list, then click where it sits on the face.
Place the 12 major points (Mirror to Other Side places the partner); then Live can drive it.</source>
        <translation>이 아바타에는 아직 특징점이 없습니다.
대응점 목록에서 점을 고른 뒤 얼굴에서 그 위치를 클릭하세요.
주요 점 12개를 배치하면 (반대쪽으로 대칭 복사가 짝을 배치) 실시간으로 움직일 수 있습니다.</translation>
    </message>
    <message>
        <source>Not placed yet: %1</source>
        <translation>아직 배치 안 됨: %1</translation>
    </message>
    <message>
        <source>Select a feature point or cluster to see its influence.</source>
        <translation>영향을 보려면 특징점이나 클러스터를 고르세요.</translation>
    </message>
    <message>
        <source>%1 (%2) moves vertices %3 % of the face away</source>
        <translation>%1 (%2)이(가) 얼굴 크기의 %3 % 떨어진 정점까지 움직입니다</translation>
    </message>
    <message>
        <source>Too wide: %1. Narrow these widths (or choose another rule) so each point moves only its own region.</source>
        <translation>너무 넓음: %1. 각 점이 자기 영역만 움직이도록 이 폭을 줄이세요 (또는 다른 규칙을 고르세요).</translation>
    </message>
    <message>
        <source>Influence of %1: how far each vertex moves with it (scale: 0 = still, 1 = as far as the point).</source>
        <translation>%1의 영향: 각 정점이 얼마나 함께 움직이는지 (눈금: 0 = 그대로, 1 = 점만큼).</translation>
    </message>
</context>
<context>
    <name>fc::ui::ShortcutsDialog</name>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>단축키</translation>
    </message>
    <message>
        <source> or </source>
        <translation> 또는 </translation>
    </message>
    <message>
        <source>Orbit the camera</source>
        <translation>카메라 회전</translation>
    </message>
    <message>
        <source>Left drag</source>
        <translation>왼쪽 드래그</translation>
    </message>
    <message>
        <source>Pan</source>
        <translation>이동</translation>
    </message>
    <message>
        <source>Middle drag, or Shift+left drag</source>
        <translation>가운데 드래그 또는 Shift+왼쪽 드래그</translation>
    </message>
    <message>
        <source>Zoom</source>
        <translation>확대/축소</translation>
    </message>
    <message>
        <source>Wheel, or right drag</source>
        <translation>휠 또는 오른쪽 드래그</translation>
    </message>
    <message>
        <source>Assign the selected feature point</source>
        <translation>선택한 특징점 지정</translation>
    </message>
    <message>
        <source>Click a vertex</source>
        <translation>정점 클릭</translation>
    </message>
    <message>
        <source>Move a feature point</source>
        <translation>특징점 옮기기</translation>
    </message>
    <message>
        <source>Drag its marker onto another vertex</source>
        <translation>표식을 다른 정점으로 드래그</translation>
    </message>
    <message>
        <source>Paint the selected cluster (brush on)</source>
        <translation>선택한 클러스터 칠하기 (브러시 켬)</translation>
    </message>
    <message>
        <source>Left drag; Alt+drag orbits</source>
        <translation>왼쪽 드래그; Alt+드래그는 회전</translation>
    </message>
    <message>
        <source>Test pose (Widths dock)</source>
        <translation>테스트 포즈 (폭 창)</translation>
    </message>
    <message>
        <source>Drag a marker</source>
        <translation>표식 드래그</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>동작</translation>
    </message>
    <message>
        <source>Keys / mouse</source>
        <translation>키 / 마우스</translation>
    </message>
</context>
<context>
    <name>fc::ui::TakeExportActions</name>
    <message>
        <source>Export Take As…</source>
        <translation>테이크 내보내기…</translation>
    </message>
    <message>
        <source>Write the take for Blender, Unity, Unreal: glTF (.glb), PC2 point cache, BVH or ARKit CSV</source>
        <translation>Blender, Unity, Unreal용으로 테이크 저장: glTF(.glb), PC2 포인트 캐시, BVH 또는 ARKit CSV</translation>
    </message>
    <message>
        <source>Stream to VMC Receiver</source>
        <translation>VMC 수신기로 스트리밍</translation>
    </message>
    <message>
        <source>Send the head and ARKit blendshapes of every frame over the VMC protocol (OSC/UDP)</source>
        <translation>매 프레임의 머리와 ARKit 블렌드셰이프를 VMC 프로토콜(OSC/UDP)로 보냅니다</translation>
    </message>
    <message>
        <source>VMC Receiver…</source>
        <translation>VMC 수신기…</translation>
    </message>
    <message>
        <source>VMC → %1</source>
        <translation>VMC → %1</translation>
    </message>
    <message>
        <source>Nothing recorded yet: record a take (F7) or load one first.</source>
        <translation>아직 녹화된 것이 없습니다: 먼저 테이크를 녹화(F7)하거나 불러오세요.</translation>
    </message>
    <message>
        <source>glTF 2.0 binary, morph targets + animation (*.glb)</source>
        <translation>glTF 2.0 바이너리, 모프 타깃 + 애니메이션 (*.glb)</translation>
    </message>
    <message>
        <source>PC2 point cache + rest OBJ (*.pc2)</source>
        <translation>PC2 포인트 캐시 + 기본 OBJ (*.pc2)</translation>
    </message>
    <message>
        <source>BVH head motion (*.bvh)</source>
        <translation>BVH 머리 움직임 (*.bvh)</translation>
    </message>
    <message>
        <source>ARKit blendshapes, Live Link Face CSV (*.csv)</source>
        <translation>ARKit 블렌드셰이프, Live Link Face CSV (*.csv)</translation>
    </message>
    <message>
        <source>Export Take As</source>
        <translation>테이크 내보내기</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>%1 내보내는 중…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>취소</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 내보냄</translation>
    </message>
    <message>
        <source>Export cancelled: nothing written.</source>
        <translation>내보내기 취소됨: 아무것도 쓰지 않았습니다.</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>내보내기 실패: %1</translation>
    </message>
    <message>
        <source>VMC streaming stopped (%1 frames sent, %2 dropped)</source>
        <translation>VMC 스트리밍 중지됨 (%1 프레임 전송, %2 누락)</translation>
    </message>
    <message>
        <source>Cannot stream to %1: %2</source>
        <translation>%1(으)로 스트리밍할 수 없음: %2</translation>
    </message>
    <message>
        <source>Streaming to the VMC receiver at %1</source>
        <translation>%1의 VMC 수신기로 스트리밍 중</translation>
    </message>
    <message>
        <source>VMC Receiver</source>
        <translation>VMC 수신기</translation>
    </message>
    <message>
        <source>Host and port of the receiver (VSeeFace, Warudo, VNyan…; default port 39539):</source>
        <translation>수신기의 호스트와 포트 (VSeeFace, Warudo, VNyan…; 기본 포트 39539):</translation>
    </message>
    <message>
        <source>%1: the name must end in .glb, .pc2, .bvh or .csv</source>
        <translation>%1: 이름은 .glb, .pc2, .bvh 또는 .csv로 끝나야 합니다</translation>
    </message>
    <message>
        <source>No avatar is open.</source>
        <translation>열린 아바타가 없습니다.</translation>
    </message>
</context>
<context>
    <name>fc::ui::WidthPanel</name>
    <message>
        <source>Width rule:</source>
        <translation>폭 규칙:</translation>
    </message>
    <message>
        <source>How each cluster&apos;s Gaussian width σ is computed (see docs/width-rules.md)</source>
        <translation>각 클러스터의 가우시안 폭 σ를 계산하는 방법 (docs/width-rules.md 참조)</translation>
    </message>
    <message>
        <source>Cluster</source>
        <translation>클러스터</translation>
    </message>
    <message>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <source>Rule</source>
        <translation>규칙</translation>
    </message>
    <message>
        <source>Manual width of the selected cluster:</source>
        <translation>선택한 클러스터의 수동 폭:</translation>
    </message>
    <message>
        <source>Use &amp;Rule Value</source>
        <translation>규칙 값 사용(&amp;R)</translation>
    </message>
    <message>
        <source>Reset &amp;Pose</source>
        <translation>포즈 초기화(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Test pose (drag a marker)</source>
        <translation>테스트 포즈(&amp;T) (표식 드래그)</translation>
    </message>
    <message>
        <source>Drag a feature marker in the view to deform the mesh through the rig</source>
        <translation>보기에서 특징점 표식을 드래그하면 리그를 통해 메시가 변형됩니다</translation>
    </message>
</context>
</TS>
