<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
  <context>
    <name>QObject</name>
    <message>
      <source>%1: %2.%3 must be a list of 4 pixel coordinates [u1, v1, u2, v2]</source>
      <translation>%1：%2.%3 必須是 4 個像素座標的清單 [u1, v1, u2, v2]</translation>
    </message>
    <message>
      <source>%1: %2.%3 holds a value that is not a number</source>
      <translation>%1：%2.%3 含有非數字的值</translation>
    </message>
    <message>
      <source>%1: cannot append the desired features (%2)</source>
      <translation>%1：無法附加期望特徵（%2）</translation>
    </message>
    <message>
      <source>%1: write failed (%2)</source>
      <translation>%1：寫入失敗（%2）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::Engine</name>
    <message>
      <source>emergency stop</source>
      <translation>緊急停止</translation>
    </message>
    <message>
      <source>Cannot open the source %1: %2</source>
      <translation>無法開啟影像來源 %1：%2</translation>
    </message>
    <message>
      <source>Camera: %1</source>
      <translation>攝影機：%1</translation>
    </message>
    <message>
      <source>Cannot start the camera %1: %2</source>
      <translation>無法啟動攝影機 %1：%2</translation>
    </message>
    <message>
      <source>Unknown robot '%1' (use sim, serial:DEVICE or none)</source>
      <translation>未知的機器人「%1」（請用 sim、serial:裝置 或 none）</translation>
    </message>
    <message>
      <source>robot link %1</source>
      <translation>機器人連線 %1</translation>
    </message>
    <message>
      <source>Cannot start the robot %1: %2</source>
      <translation>無法啟動機器人 %1：%2</translation>
    </message>
    <message>
      <source>Cannot record into %1: %2</source>
      <translation>無法錄製到 %1：%2</translation>
    </message>
    <message>
      <source>Recording: %1</source>
      <translation>錄製：%1</translation>
    </message>
    <message>
      <source>Source: %1</source>
      <translation>影像來源：%1</translation>
    </message>
    <message>
      <source>source ended</source>
      <translation>影像來源已結束</translation>
    </message>
    <message>
      <source>Recording stopped: %1</source>
      <translation>錄製已停止：%1</translation>
    </message>
    <message>
      <source>no robot</source>
      <translation>無機器人</translation>
    </message>
    <message>
      <source>emergency stop released: press Start to resume</source>
      <translation>緊急停止已解除：按「開始」以繼續</translation>
    </message>
    <message>
      <source>held: %1</source>
      <translation>保持靜止：%1</translation>
    </message>
    <message>
      <source>cannot start: %1</source>
      <translation>無法開始：%1</translation>
    </message>
    <message>
      <source>resumed (--auto-resume)</source>
      <translation>已自動繼續（--auto-resume）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::SerialRobot</name>
    <message>
      <source>robot error %1: %2</source>
      <translation>機器人錯誤 %1：%2</translation>
    </message>
    <message>
      <source>serial robot on %1</source>
      <translation>%1 上的序列埠機器人</translation>
    </message>
    <message>
      <source>the robot's session restarted (a reboot or a new line): press Start to resume</source>
      <translation>機器人的連線階段已重新開始（重新開機或新的線路）：按「開始」以繼續</translation>
    </message>
    <message>
      <source>robot state refused: %1</source>
      <translation>已拒絕機器人狀態：%1</translation>
    </message>
    <message>
      <source>robot state refused (%1): press Start to resume</source>
      <translation>已拒絕機器人狀態（%1）：按「開始」以繼續</translation>
    </message>
    <message>
      <source>robot error %1 (unknown to this host): %2</source>
      <translation>機器人錯誤 %1（本主機不認得）：%2</translation>
    </message>
    <message>
      <source>the robot's E-stop is pressed</source>
      <translation>機器人的緊急停止鈕已按下</translation>
    </message>
    <message>
      <source>robot motor fault</source>
      <translation>機器人馬達故障</translation>
    </message>
    <message>
      <source>robot encoder fault</source>
      <translation>機器人編碼器故障</translation>
    </message>
    <message>
      <source>a joint is at its limit</source>
      <translation>有關節已到極限</translation>
    </message>
    <message>
      <source>the gripper did not reach its position</source>
      <translation>夾爪未到達其位置</translation>
    </message>
    <message>
      <source>link restored: press Start to resume</source>
      <translation>連線已恢復：按「開始」以繼續</translation>
    </message>
    <message>
      <source>robot link %1: the robot is stopped</source>
      <translation>機器人連線%1：機器人已停止</translation>
    </message>
    <message>
      <source>robot E-stop pressed</source>
      <translation>機器人的緊急停止鈕被按下</translation>
    </message>
    <message>
      <source>%1: press Start when it is cleared</source>
      <translation>%1：排除後按「開始」</translation>
    </message>
    <message>
      <source>the robot's watchdog stopped it (no command reached it for %1 ms): press Start to resume</source>
      <translation>機器人的看門狗使其停止（%1 毫秒內未收到命令）：按「開始」以繼續</translation>
    </message>
    <message>
      <source>the robot rejected a command: press Start to resume</source>
      <translation>機器人拒絕了一個命令：按「開始」以繼續</translation>
    </message>
    <message>
      <source>robot battery low</source>
      <translation>機器人電池電量低</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::SimRobot</name>
    <message>
      <source>simulated</source>
      <translation>模擬</translation>
    </message>
    <message>
      <source>simulated robot (in process)</source>
      <translation>模擬機器人（程序內）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::CalibrationDialog</name>
    <message>
      <source>Camera calibration and depth reference</source>
      <translation>攝影機校正與深度參考</translation>
    </message>
    <message>
      <source>&lt;ol&gt;&lt;li&gt;Stand the target upright in front of the camera, facing it, the camera level.&lt;/li&gt;&lt;li&gt;Measure the distance from the camera's lens to the target's axis (the can's centre line) and enter it below.&lt;/li&gt;&lt;li&gt;Check on the video that the far features (both corners) are detected.&lt;/li&gt;&lt;li&gt;Press &lt;b&gt;Capture&lt;/b&gt;: lx and ly follow from the corners' image size (3.4, 3.5); the detected depth is compared with the distance.&lt;/li&gt;&lt;li&gt;Apply to the engine, or save a camera file.&lt;/li&gt;&lt;/ol&gt;</source>
      <translation>&lt;ol&gt;&lt;li&gt;將目標物直立放在攝影機正前方，面向攝影機，攝影機保持水平。&lt;/li&gt;&lt;li&gt;量測攝影機鏡頭到目標物軸心（罐子中心線）的距離，並輸入於下方。&lt;/li&gt;&lt;li&gt;在影像上確認遠距特徵（兩個角點）已被偵測到。&lt;/li&gt;&lt;li&gt;按下&lt;b&gt;擷取&lt;/b&gt;：由角點的影像尺寸求得 lx 與 ly（3.4、3.5），並將偵測到的深度與距離比較。&lt;/li&gt;&lt;li&gt;套用至引擎，或儲存攝影機檔。&lt;/li&gt;&lt;/ol&gt;</translation>
    </message>
    <message>
      <source> cm</source>
      <translation> 公分</translation>
    </message>
    <message>
      <source>Camera to target axis</source>
      <translation>攝影機至目標物軸心</translation>
    </message>
    <message>
      <source>Capture</source>
      <translation>擷取</translation>
    </message>
    <message>
      <source>Apply to engine</source>
      <translation>套用至引擎</translation>
    </message>
    <message>
      <source>Save camera file…</source>
      <translation>儲存攝影機檔…</translation>
    </message>
    <message>
      <source>Save camera file</source>
      <translation>儲存攝影機檔</translation>
    </message>
    <message>
      <source>YAML (*.yaml *.yml)</source>
      <translation>YAML（*.yaml *.yml）</translation>
    </message>
    <message>
      <source>No frame yet: start the source first.</source>
      <translation>尚無影像：請先啟動來源。</translation>
    </message>
    <message>
      <source>The far features are not detected in the current frame.</source>
      <translation>目前影像中未偵測到遠距特徵。</translation>
    </message>
    <message>
      <source>No target specification is configured.</source>
      <translation>未設定目標物規格。</translation>
    </message>
    <message>
      <source>This view cannot be used (corners too close, or the target too near).</source>
      <translation>此視角無法使用（角點太接近，或目標物太近）。</translation>
    </message>
    <message>
      <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;lx&lt;/td&gt;&lt;td align=right&gt;&lt;b&gt;%1&lt;/b&gt; px&lt;/td&gt;&lt;td&gt;(now %2)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;ly&lt;/td&gt;&lt;td align=right&gt;&lt;b&gt;%3&lt;/b&gt; px&lt;/td&gt;&lt;td&gt;(now %4)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;detected depth&lt;/td&gt;&lt;td align=right&gt;%5 cm&lt;/td&gt;&lt;td&gt;(axis at %6 cm, target %7)&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
      <translation>&lt;table&gt;&lt;tr&gt;&lt;td&gt;lx&lt;/td&gt;&lt;td align=right&gt;&lt;b&gt;%1&lt;/b&gt; px&lt;/td&gt;&lt;td&gt;（目前 %2）&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;ly&lt;/td&gt;&lt;td align=right&gt;&lt;b&gt;%3&lt;/b&gt; px&lt;/td&gt;&lt;td&gt;（目前 %4）&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;偵測深度&lt;/td&gt;&lt;td align=right&gt;%5 公分&lt;/td&gt;&lt;td&gt;（軸心在 %6 公分，目標物 %7）&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
      <source>One view (thesis)</source>
      <translation>單一視角（論文）</translation>
    </message>
    <message>
      <source>Chessboard</source>
      <translation>棋盤格</translation>
    </message>
    <message>
      <source> mm</source>
      <translation> 公釐</translation>
    </message>
    <message>
      <source>Inner corners across</source>
      <translation>橫向內角點數</translation>
    </message>
    <message>
      <source>Inner corners down</source>
      <translation>縱向內角點數</translation>
    </message>
    <message>
      <source>Square size</source>
      <translation>方格大小</translation>
    </message>
    <message>
      <source>Add view</source>
      <translation>加入視角</translation>
    </message>
    <message>
      <source>Collect automatically</source>
      <translation>自動收集</translation>
    </message>
    <message>
      <source>Clear views</source>
      <translation>清除視角</translation>
    </message>
    <message>
      <source>Save calibration file…</source>
      <translation>儲存校正檔…</translation>
    </message>
    <message>
      <source>Save calibration file</source>
      <translation>儲存校正檔</translation>
    </message>
    <message>
      <source>The inner corners across and down must differ (the board's orientation must be unambiguous).</source>
      <translation>橫向與縱向內角點數必須不同（棋盤格的方向必須明確）。</translation>
    </message>
    <message>
      <source>The frame is %1x%2, the views so far %3x%4: clear the views first.</source>
      <translation>影像為 %1x%2，已收集的視角為 %3x%4：請先清除視角。</translation>
    </message>
    <message>
      <source>No %1x%2 chessboard found in the current frame (the whole board must be in view).</source>
      <translation>目前影像中找不到 %1x%2 棋盤格（整個棋盤格必須在視野中）。</translation>
    </message>
    <message numerus="yes">
      <source>%n view(s).</source>
      <translation>
        <numerusform>%n 個視角。</numerusform>
      </translation>
    </message>
    <message>
      <source>At least %1 are needed.</source>
      <translation>至少需要 %1 個。</translation>
    </message>
    <message>
      <source>Move the board into the grey cells too: the corners must reach every cell of the grid.</source>
      <translation>也請將棋盤格移到灰色格子：角點必須涵蓋格網的每一格。</translation>
    </message>
    <message>
      <source>RMS reprojection error %1 px (worst view %2 px).</source>
      <translation>RMS 重投影誤差 %1 px（最差視角 %2 px）。</translation>
    </message>
    <message>
      <source>lx %1, ly %2, cx %3, cy %4 px; k1 %5, k2 %6, p1 %7, p2 %8, k3 %9</source>
      <translation>lx %1、ly %2、cx %3、cy %4 px；k1 %5、k2 %6、p1 %7、p2 %8、k3 %9</translation>
    </message>
    <message>
      <source>The calibration failed on these views: clear them and start again.</source>
      <translation>這些視角的校正失敗：請清除後重新開始。</translation>
    </message>
    <message>
      <source>%1: cannot write the file.</source>
      <translation>%1：無法寫入檔案。</translation>
    </message>
    <message>
      <source>No calibration yet: add views first.</source>
      <translation>尚無校正：請先加入視角。</translation>
    </message>
    <message>
      <source>Board</source>
      <translation>校正板</translation>
    </message>
    <message>
      <source>&lt;ol&gt;&lt;li&gt;Print a chessboard or a ChArUco board (&lt;tt&gt;visgrasp-cli calibrate --print-board&lt;/tt&gt;), glue it flat, and enter its kind and size.&lt;/li&gt;&lt;li&gt;Hold it in view (a chessboard whole, a ChArUco board may leave the image), near and far, tilted each way, and in every part of the image: press &lt;b&gt;Add view&lt;/b&gt;, or let the views be collected automatically while you move it.&lt;/li&gt;&lt;li&gt;At least %1 views whose corners reach every cell of the grid below: the calibration and its RMS reprojection error (under 0.5 px is good) follow each new view.&lt;/li&gt;&lt;li&gt;Apply to the engine, or save an OpenCV calibration file.&lt;/li&gt;&lt;/ol&gt;</source>
      <translation>&lt;ol&gt;&lt;li&gt;列印棋盤格或 ChArUco 校正板（&lt;tt&gt;visgrasp-cli calibrate --print-board&lt;/tt&gt;），平整黏貼，並輸入其種類與大小。&lt;/li&gt;&lt;li&gt;讓校正板保持在視野中（棋盤格須完整入鏡，ChArUco 校正板可超出影像），遠近、各方向傾斜，並涵蓋影像各處：按&lt;b&gt;加入視角&lt;/b&gt;，或在移動時讓視角自動收集。&lt;/li&gt;&lt;li&gt;至少 %1 個視角，且其角點涵蓋下方格網的每一格：每加入一個視角就會更新校正及其 RMS 重投影誤差（低於 0.5 px 為佳）。&lt;/li&gt;&lt;li&gt;套用至引擎，或儲存 OpenCV 校正檔。&lt;/li&gt;&lt;/ol&gt;</translation>
    </message>
    <message>
      <source>ChArUco</source>
      <translation>ChArUco</translation>
    </message>
    <message>
      <source>Marker size</source>
      <translation>標記大小</translation>
    </message>
    <message>
      <source>Dictionary</source>
      <translation>字典</translation>
    </message>
    <message>
      <source>Squares across</source>
      <translation>橫向方格數</translation>
    </message>
    <message>
      <source>Squares down</source>
      <translation>縱向方格數</translation>
    </message>
    <message>
      <source>The marker must be smaller than the square.</source>
      <translation>標記必須小於方格。</translation>
    </message>
    <message>
      <source>The dictionary has fewer markers than the board needs (%1): choose a larger one.</source>
      <translation>字典的標記數少於校正板所需（%1）：請選擇較大的字典。</translation>
    </message>
    <message>
      <source>No ChArUco board found in the current frame (at least %1 of its corners, not all on one line).</source>
      <translation>目前影像中找不到 ChArUco 校正板（至少需要 %1 個角點，且不可全在一直線上）。</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::DesiredPanel</name>
    <message>
      <source>Pick on image</source>
      <translation>在影像上點選</translation>
    </message>
    <message>
      <source>Click the top-left then the bottom-right corner on the video, or drag a rectangle</source>
      <translation>在影像上先點左上角再點右下角，或拖曳出矩形</translation>
    </message>
    <message>
      <source>Capture detection</source>
      <translation>擷取偵測結果</translation>
    </message>
    <message>
      <source>Use the features detected in the current frame, with the current camera tilt</source>
      <translation>使用目前影像偵測到的特徵及目前的攝影機俯仰角</translation>
    </message>
    <message>
      <source>Clear</source>
      <translation>清除</translation>
    </message>
    <message>
      <source>Far (approach far)</source>
      <translation>遠距（遠距接近）</translation>
    </message>
    <message>
      <source>Near (approach near, grasp)</source>
      <translation>近距（近距接近、夾取）</translation>
    </message>
    <message>
      <source>Capture: no far features detected in the current frame</source>
      <translation>擷取：目前影像中未偵測到遠距特徵</translation>
    </message>
    <message>
      <source>Capture: no near features detected in the current frame</source>
      <translation>擷取：目前影像中未偵測到近距特徵</translation>
    </message>
    <message>
      <source>The target's top-left and bottom-right corners in the image when the robot is where it should stop; saved with the profile.</source>
      <translation>機器人應停止位置時，目標物左上角與右下角在影像中的位置；隨設定檔儲存。</translation>
    </message>
    <message>
      <source>not set</source>
      <translation>未設定</translation>
    </message>
    <message>
      <source>(%1, %2) – (%3, %4) px
camera tilt %5°</source>
      <translation>(%1, %2) – (%3, %4) px
攝影機俯仰角 %5°</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::MainWindow</name>
    <message>
      <source>visgrasp — visual servoing and grasping</source>
      <translation>visgrasp — 視覺伺服與夾取</translation>
    </message>
    <message>
      <source>error</source>
      <translation>錯誤</translation>
    </message>
    <message>
      <source>run</source>
      <translation>執行</translation>
    </message>
    <message>
      <source>Run finished: %1</source>
      <translation>執行結束：%1</translation>
    </message>
    <message>
      <source>record</source>
      <translation>記錄</translation>
    </message>
    <message>
      <source>recording into %1</source>
      <translation>記錄至 %1</translation>
    </message>
    <message>
      <source>desired</source>
      <translation>期望特徵</translation>
    </message>
    <message>
      <source>desired features sent to the engine</source>
      <translation>期望特徵已送至引擎</translation>
    </message>
    <message>
      <source>Load profile…</source>
      <translation>載入設定檔…</translation>
    </message>
    <message>
      <source>Save profile…</source>
      <translation>儲存設定檔…</translation>
    </message>
    <message>
      <source>Tuning</source>
      <translation>調校</translation>
    </message>
    <message>
      <source>Desired features</source>
      <translation>期望特徵</translation>
    </message>
    <message>
      <source>Robot link</source>
      <translation>機器人連線</translation>
    </message>
    <message>
      <source>Events</source>
      <translation>事件</translation>
    </message>
    <message>
      <source>Load tuning profile</source>
      <translation>載入調校設定檔</translation>
    </message>
    <message>
      <source>Profiles (*.yaml *.yml)</source>
      <translation>設定檔（*.yaml *.yml）</translation>
    </message>
    <message>
      <source>Save tuning profile</source>
      <translation>儲存調校設定檔</translation>
    </message>
    <message>
      <source>&amp;Source and robot…</source>
      <translation>來源與機器人(&amp;S)…</translation>
    </message>
    <message>
      <source>Open recorded &amp;run…</source>
      <translation>開啟記錄的執行(&amp;R)…</translation>
    </message>
    <message>
      <source>Start</source>
      <translation>開始</translation>
    </message>
    <message>
      <source>Pause</source>
      <translation>暫停</translation>
    </message>
    <message>
      <source>Pause / resume (Space); the robot stops while paused</source>
      <translation>暫停／繼續（空白鍵）；暫停時機器人停止</translation>
    </message>
    <message>
      <source>Stop</source>
      <translation>停止</translation>
    </message>
    <message>
      <source>● Record</source>
      <translation>● 記錄</translation>
    </message>
    <message>
      <source>Next frame</source>
      <translation>下一張影像</translation>
    </message>
    <message>
      <source>Previous frame</source>
      <translation>上一張影像</translation>
    </message>
    <message>
      <source>EMERGENCY STOP</source>
      <translation>緊急停止</translation>
    </message>
    <message>
      <source>Emergency stop (Esc): zero velocity at once, latched</source>
      <translation>緊急停止（Esc）：立即零速度並鎖定</translation>
    </message>
    <message>
      <source>Release emergency stop</source>
      <translation>解除緊急停止</translation>
    </message>
    <message>
      <source>Load tuning profile…</source>
      <translation>載入調校設定檔…</translation>
    </message>
    <message>
      <source>Save tuning profile…</source>
      <translation>儲存調校設定檔…</translation>
    </message>
    <message>
      <source>Export all plots…</source>
      <translation>匯出所有圖表…</translation>
    </message>
    <message>
      <source>Camera calibration…</source>
      <translation>攝影機校正…</translation>
    </message>
    <message>
      <source>calibration</source>
      <translation>校正</translation>
    </message>
    <message>
      <source>camera lx = %1 px, ly = %2 px applied</source>
      <translation>已套用攝影機 lx = %1 px、ly = %2 px</translation>
    </message>
    <message>
      <source>&amp;Quit</source>
      <translation>結束(&amp;Q)</translation>
    </message>
    <message>
      <source>Corner candidates</source>
      <translation>角點候選</translation>
    </message>
    <message>
      <source>Far features</source>
      <translation>遠距特徵</translation>
    </message>
    <message>
      <source>Near features</source>
      <translation>近距特徵</translation>
    </message>
    <message>
      <source>Error vectors</source>
      <translation>誤差向量</translation>
    </message>
    <message>
      <source>Info text (ID, depth, behaviour)</source>
      <translation>資訊文字（編號、深度、行為）</translation>
    </message>
    <message>
      <source>Cursor pixel readout</source>
      <translation>游標像素讀值</translation>
    </message>
    <message>
      <source>&amp;File</source>
      <translation>檔案(&amp;F)</translation>
    </message>
    <message>
      <source>&amp;Run</source>
      <translation>執行(&amp;R)</translation>
    </message>
    <message>
      <source>&amp;View</source>
      <translation>檢視(&amp;V)</translation>
    </message>
    <message>
      <source>Overlays</source>
      <translation>疊加圖層</translation>
    </message>
    <message>
      <source>Language</source>
      <translation>語言</translation>
    </message>
    <message>
      <source>System default</source>
      <translation>系統預設</translation>
    </message>
    <message>
      <source>The language changes at the next start.</source>
      <translation>語言將於下次啟動時變更。</translation>
    </message>
    <message>
      <source>&amp;Tools</source>
      <translation>工具(&amp;T)</translation>
    </message>
    <message>
      <source>&amp;Help</source>
      <translation>說明(&amp;H)</translation>
    </message>
    <message>
      <source>Keyboard shortcuts</source>
      <translation>鍵盤快速鍵</translation>
    </message>
    <message>
      <source>About visgrasp</source>
      <translation>關於 visgrasp</translation>
    </message>
    <message>
      <source>&lt;b&gt;visgrasp %1&lt;/b&gt;&lt;br&gt;Vision-guided grasping for a mobile manipulator (image-based visual servoing).</source>
      <translation>&lt;b&gt;visgrasp %1&lt;/b&gt;&lt;br&gt;行動機械手臂的視覺導引夾取（影像式視覺伺服）。</translation>
    </message>
    <message>
      <source>Run</source>
      <translation>執行</translation>
    </message>
    <message>
      <source>EMERGENCY STOP  (Esc)</source>
      <translation>緊急停止（Esc）</translation>
    </message>
    <message>
      <source>link</source>
      <translation>連線</translation>
    </message>
    <message>
      <source>open</source>
      <translation>開啟</translation>
    </message>
    <message>
      <source>%1 with robot %2</source>
      <translation>%1，機器人 %2</translation>
    </message>
    <message>
      <source>simulated</source>
      <translation>模擬</translation>
    </message>
    <message>
      <source>no robot</source>
      <translation>無機器人</translation>
    </message>
    <message>
      <source>E-STOPPED — Ctrl+Shift+E to release</source>
      <translation>已緊急停止 — Ctrl+Shift+E 解除</translation>
    </message>
    <message>
      <source>safety</source>
      <translation>安全</translation>
    </message>
    <message>
      <source>Emergency stop: the robot is stopped. Release with Run ▸ Release emergency stop (Ctrl+Shift+E).</source>
      <translation>緊急停止：機器人已停止。請用 執行 ▸ 解除緊急停止（Ctrl+Shift+E）解除。</translation>
    </message>
    <message>
      <source>profile</source>
      <translation>設定檔</translation>
    </message>
    <message>
      <source>saved %1</source>
      <translation>已儲存 %1</translation>
    </message>
    <message>
      <source>loaded %1</source>
      <translation>已載入 %1</translation>
    </message>
    <message>
      <source>Open recorded run</source>
      <translation>開啟記錄的執行</translation>
    </message>
    <message>
      <source>simulator: %1</source>
      <translation>模擬器：%1</translation>
    </message>
    <message>
      <source>replay: %1</source>
      <translation>重播：%1</translation>
    </message>
    <message>
      <source>simulated robot</source>
      <translation>模擬機器人</translation>
    </message>
    <message>
      <source>robot on %1</source>
      <translation>機器人於 %1</translation>
    </message>
    <message>
      <source>Play</source>
      <translation>播放</translation>
    </message>
    <message>
      <source>Resume</source>
      <translation>繼續</translation>
    </message>
    <message>
      <source>switch</source>
      <translation>切換</translation>
    </message>
    <message>
      <source>grasp</source>
      <translation>夾取</translation>
    </message>
    <message>
      <source>reached</source>
      <translation>到達</translation>
    </message>
    <message>
      <source>robot</source>
      <translation>機器人</translation>
    </message>
    <message>
      <source>source</source>
      <translation>來源</translation>
    </message>
    <message>
      <source>target lost</source>
      <translation>目標遺失</translation>
    </message>
    <message>
      <source>The operator's Start: the robot moves again</source>
      <translation>操作員的「開始」：機器人再次移動</translation>
    </message>
    <message>
      <source>Emergency stop</source>
      <translation>緊急停止</translation>
    </message>
    <message>
      <source>Robot link lost: the robot is stopped.</source>
      <translation>機器人連線中斷：機器人已停止。</translation>
    </message>
    <message>
      <source>Held: %1</source>
      <translation>保持靜止：%1</translation>
    </message>
    <message>
      <source>Run failed: %1 (%2)</source>
      <translation>執行失敗：%1（%2）</translation>
    </message>
    <message>
      <source>recording closed</source>
      <translation>錄製已關閉</translation>
    </message>
    <message>
      <source>tuning</source>
      <translation>調校</translation>
    </message>
    <message>
      <source>Start the run (opens the source and the robot); after Stop, from the beginning</source>
      <translation>開始執行（開啟來源與機器人）；停止後從頭開始</translation>
    </message>
    <message>
      <source>Restart</source>
      <translation>重新開始</translation>
    </message>
    <message>
      <source>Run the source again from its beginning (Ctrl+R)</source>
      <translation>從頭重新執行來源（Ctrl+R）</translation>
    </message>
    <message>
      <source>End the run and close the recording; Start runs it again</source>
      <translation>結束執行並關閉錄製；按「開始」可再次執行</translation>
    </message>
    <message>
      <source>Record the run (frames, telemetry, events) into a new folder in the recording folder, from the next tick; before Start: from the run's first tick</source>
      <translation>將執行過程（影像、遙測、事件）錄製到錄製資料夾中的新資料夾，從下一個週期開始；在開始前按下：從第一個週期開始</translation>
    </message>
    <message>
      <source>Recording folder…</source>
      <translation>錄製資料夾…</translation>
    </message>
    <message>
      <source>Where new recordings go (the run goes on meanwhile)</source>
      <translation>新錄製存放的位置（執行不受影響）</translation>
    </message>
    <message>
      <source>Recording folder</source>
      <translation>錄製資料夾</translation>
    </message>
    <message>
      <source>export</source>
      <translation>匯出</translation>
    </message>
    <message>
      <source>Esc	emergency stop (anywhere in the application)
Ctrl+Shift+E	release the emergency stop
Space	pause / resume (replay: play / pause)
Ctrl+R	restart the run from the beginning
Left / Right	previous / next frame of a replay
Ctrl+O	source and robot
Ctrl+S	save the tuning profile</source>
      <translation>Esc	緊急停止（在應用程式任何地方）
Ctrl+Shift+E	解除緊急停止
空白鍵	暫停／繼續（重播：播放／暫停）
Ctrl+R	從頭重新執行
左／右	重播的上一張／下一張影像
Ctrl+O	來源與機器人
Ctrl+S	儲存調校設定檔</translation>
    </message>
    <message>
      <source>new recordings go into %1</source>
      <translation>新錄製存放於 %1</translation>
    </message>
    <message>
      <source>armed: the next run records into %1</source>
      <translation>已預備：下一次執行將錄製到 %1</translation>
    </message>
    <message>
      <source>nothing open</source>
      <translation>未開啟任何來源</translation>
    </message>
    <message>
      <source>This source brings its own desired features. The run uses yours; use the source's instead?</source>
      <translation>此來源帶有自己的期望特徵。目前執行使用您的期望特徵；要改用來源的嗎？</translation>
    </message>
    <message>
      <source>Keep mine</source>
      <translation>保留我的</translation>
    </message>
    <message>
      <source>Use the source's</source>
      <translation>使用來源的</translation>
    </message>
    <message>
      <source>the source's desired features are used</source>
      <translation>已改用來源的期望特徵</translation>
    </message>
    <message>
      <source>ended</source>
      <translation>已結束</translation>
    </message>
    <message>
      <source>paused</source>
      <translation>已暫停</translation>
    </message>
    <message>
      <source>Runs</source>
      <translation>執行紀錄</translation>
    </message>
    <message>
      <source>run %1</source>
      <translation>第 %1 次</translation>
    </message>
    <message>
      <source>Starting the simulator (%1)…</source>
      <translation>正在啟動模擬器（%1）…</translation>
    </message>
    <message>
      <source>Opening the recorded run %1…</source>
      <translation>正在開啟錄製的執行 %1…</translation>
    </message>
    <message>
      <source>Opening camera %1…</source>
      <translation>正在開啟攝影機 %1…</translation>
    </message>
    <message>
      <source>Opening %1…</source>
      <translation>正在開啟 %1…</translation>
    </message>
    <message>
      <source>Waiting for the first frame…</source>
      <translation>等待第一張影像…</translation>
    </message>
    <message>
      <source>Nothing open: choose a source with Source and robot… (Ctrl+O)</source>
      <translation>未開啟任何來源：請用「來源與機器人…」（Ctrl+O）選擇</translation>
    </message>
    <message>
      <source>the run's robot on %1 (nothing moves until Start)</source>
      <translation>本次執行的機器人在 %1（按「開始」前不會移動）</translation>
    </message>
    <message>
      <source>the run's robot link closed</source>
      <translation>本次執行的機器人連線已關閉</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::PlotsPanel</name>
    <message>
      <source>Pause plots</source>
      <translation>暫停圖表</translation>
    </message>
    <message>
      <source>Freeze the plots; data keep being collected</source>
      <translation>凍結圖表；資料仍持續收集</translation>
    </message>
    <message>
      <source>Reset zoom</source>
      <translation>重設縮放</translation>
    </message>
    <message>
      <source>Axes follow the data again (drag a rectangle on a plot to zoom, right click to follow)</source>
      <translation>座標軸重新跟隨資料（在圖上拖曳矩形可縮放，按右鍵恢復跟隨）</translation>
    </message>
    <message>
      <source>Clear</source>
      <translation>清除</translation>
    </message>
    <message>
      <source>Export PNG</source>
      <translation>匯出 PNG</translation>
    </message>
    <message>
      <source> s</source>
      <translation> 秒</translation>
    </message>
    <message>
      <source>whole run</source>
      <translation>整個執行</translation>
    </message>
    <message>
      <source>Rolling window of run time shown (0: the whole run)</source>
      <translation>顯示的執行時間滾動視窗（0：整個執行）</translation>
    </message>
    <message>
      <source>Window</source>
      <translation>時間窗</translation>
    </message>
    <message>
      <source>All plots into a folder…</source>
      <translation>所有圖表至資料夾…</translation>
    </message>
    <message>
      <source>Export plots</source>
      <translation>匯出圖表</translation>
    </message>
    <message>
      <source>Export plot</source>
      <translation>匯出圖表</translation>
    </message>
    <message>
      <source>PNG images (*.png)</source>
      <translation>PNG 影像（*.png）</translation>
    </message>
    <message>
      <source>%1 plots written into %2</source>
      <translation>已將 %1 張圖寫入 %2</translation>
    </message>
    <message>
      <source>cannot create the folder %1</source>
      <translation>無法建立資料夾 %1</translation>
    </message>
    <message>
      <source>Back to live</source>
      <translation>回到即時</translation>
    </message>
    <message>
      <source>The plots show the live run again</source>
      <translation>圖表再次顯示目前的執行</translation>
    </message>
    <message>
      <source>Comparing %1 (time from each run's start; the image and path plots show the live run)</source>
      <translation>比較 %1（時間自各次執行開始起算；影像與路徑圖顯示目前的執行）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::ReplayBar</name>
    <message>
      <source>Previous frame (Left)</source>
      <translation>上一張影像（左鍵）</translation>
    </message>
    <message>
      <source>Play / pause the replay</source>
      <translation>播放／暫停重播</translation>
    </message>
    <message>
      <source>Next frame (Right)</source>
      <translation>下一張影像（右鍵）</translation>
    </message>
    <message>
      <source>Seek: the engine replays the run up to the chosen frame</source>
      <translation>跳轉：引擎將執行重播至所選影像</translation>
    </message>
    <message>
      <source>Replay speed</source>
      <translation>重播速度</translation>
    </message>
    <message>
      <source>seeking frame %1…</source>
      <translation>正在跳轉至第 %1 張…</translation>
    </message>
    <message>
      <source>no run loaded</source>
      <translation>未載入執行</translation>
    </message>
    <message>
      <source>frame %1 / %2   %3 s / %4 s</source>
      <translation>第 %1 / %2 張   %3 秒 / %4 秒</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::RunList</name>
    <message>
      <source>Run</source>
      <translation>執行</translation>
    </message>
    <message>
      <source>Source</source>
      <translation>來源</translation>
    </message>
    <message>
      <source>Gains changed</source>
      <translation>變更的增益</translation>
    </message>
    <message>
      <source>Outcome</source>
      <translation>結果</translation>
    </message>
    <message>
      <source>Time to grasp (s)</source>
      <translation>夾取所需時間（秒）</translation>
    </message>
    <message>
      <source>Tilt overshoot (°)</source>
      <translation>俯仰角超越量（°）</translation>
    </message>
    <message>
      <source>Final error (px)</source>
      <translation>最終誤差（px）</translation>
    </message>
    <message>
      <source>Frames without target</source>
      <translation>未偵測到目標的影像數</translation>
    </message>
    <message>
      <source>Re-run on this recording with the current gains</source>
      <translation>以目前增益在此錄製上重新執行</translation>
    </message>
    <message>
      <source>Export CSV…</source>
      <translation>匯出 CSV…</translation>
    </message>
    <message>
      <source>Export the run list</source>
      <translation>匯出執行紀錄</translation>
    </message>
    <message>
      <source>CSV files (*.csv)</source>
      <translation>CSV 檔案 (*.csv)</translation>
    </message>
    <message>
      <source>run list written to %1</source>
      <translation>執行紀錄已寫入 %1</translation>
    </message>
    <message>
      <source>(first)</source>
      <translation>（第一次）</translation>
    </message>
    <message>
      <source>none</source>
      <translation>無</translation>
    </message>
    <message>
      <source>ended</source>
      <translation>已結束</translation>
    </message>
    <message>
      <source>cannot write %1 (%2)</source>
      <translation>無法寫入 %1（%2）</translation>
    </message>
    <message>
      <source>Select two or more runs (Ctrl+click) to compare their curves in the plots.</source>
      <translation>選取兩次以上的執行（Ctrl+點選），即可在圖表中比較其曲線。</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::SerialPanel</name>
    <message>
      <source>Serial device: pick one or type a path (e.g. /dev/ttyUSB0, a pty)</source>
      <translation>序列裝置：選擇或輸入路徑（例如 /dev/ttyUSB0、pty）</translation>
    </message>
    <message>
      <source>Refresh</source>
      <translation>重新整理</translation>
    </message>
    <message>
      <source>List the serial ports again</source>
      <translation>重新列出序列埠</translation>
    </message>
    <message>
      <source>Port</source>
      <translation>序列埠</translation>
    </message>
    <message>
      <source>Baud</source>
      <translation>鮑率</translation>
    </message>
    <message>
      <source>none</source>
      <translation>無</translation>
    </message>
    <message>
      <source>even</source>
      <translation>偶同位</translation>
    </message>
    <message>
      <source>odd</source>
      <translation>奇同位</translation>
    </message>
    <message>
      <source>Parity</source>
      <translation>同位檢查</translation>
    </message>
    <message>
      <source>Stop bits</source>
      <translation>停止位元</translation>
    </message>
    <message>
      <source>hardware (RTS/CTS)</source>
      <translation>硬體（RTS/CTS）</translation>
    </message>
    <message>
      <source>software (XON/XOFF)</source>
      <translation>軟體（XON/XOFF）</translation>
    </message>
    <message>
      <source>Flow control</source>
      <translation>流量控制</translation>
    </message>
    <message>
      <source>Connect</source>
      <translation>連線</translation>
    </message>
    <message>
      <source>Traffic (decoded frames)</source>
      <translation>通訊內容（已解碼訊框）</translation>
    </message>
    <message>
      <source>Monitor</source>
      <translation>監看</translation>
    </message>
    <message>
      <source>Clear</source>
      <translation>清除</translation>
    </message>
    <message>
      <source>Robot: %1, protocol v%2, %3 range sensors, state every %4 ms</source>
      <translation>機器人：%1，協定 v%2，%3 個測距感測器，每 %4 毫秒回報狀態</translation>
    </message>
    <message>
      <source>Connect: choose a port and a baud rate first</source>
      <translation>連線：請先選擇序列埠與鮑率</translation>
    </message>
    <message>
      <source>Disconnect</source>
      <translation>中斷連線</translation>
    </message>
    <message>
      <source>Link: &lt;b style="color:%1"&gt;%2&lt;/b&gt;</source>
      <translation>連線：&lt;b style="color:%1"&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
      <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;sent&lt;/td&gt;&lt;td align=right&gt;%1 frames&lt;/td&gt;&lt;td align=right&gt;%2 B&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;received&lt;/td&gt;&lt;td align=right&gt;%3 frames&lt;/td&gt;&lt;td align=right&gt;%4 B&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;CRC errors&lt;/td&gt;&lt;td align=right&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;resyncs&lt;/td&gt;&lt;td align=right&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;dropped&lt;/td&gt;&lt;td align=right&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;sequence gaps&lt;/td&gt;&lt;td align=right&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;reconnects&lt;/td&gt;&lt;td align=right&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
      <translation>&lt;table&gt;&lt;tr&gt;&lt;td&gt;已傳送&lt;/td&gt;&lt;td align=right&gt;%1 訊框&lt;/td&gt;&lt;td align=right&gt;%2 B&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;已接收&lt;/td&gt;&lt;td align=right&gt;%3 訊框&lt;/td&gt;&lt;td align=right&gt;%4 B&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;CRC 錯誤&lt;/td&gt;&lt;td align=right&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;重新同步&lt;/td&gt;&lt;td align=right&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;丟棄&lt;/td&gt;&lt;td align=right&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;序號缺漏&lt;/td&gt;&lt;td align=right&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;重新連線&lt;/td&gt;&lt;td align=right&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</translation>
    </message>
    <message>
      <source>Link (the run's robot on %1): &lt;b style="color:%2"&gt;%3&lt;/b&gt;</source>
      <translation>連線（執行中的機器人，位於 %1）：&lt;b style="color:%2"&gt;%3&lt;/b&gt;</translation>
    </message>
    <message>
      <source>port error: %1</source>
      <translation>序列埠錯誤：%1</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::SourceDialog</name>
    <message>
      <source>Source and robot</source>
      <translation>來源與機器人</translation>
    </message>
    <message>
      <source>Simulator scenario</source>
      <translation>模擬器情境</translation>
    </message>
    <message>
      <source>Camera</source>
      <translation>攝影機</translation>
    </message>
    <message>
      <source>Video file</source>
      <translation>影片檔</translation>
    </message>
    <message>
      <source>Image folder</source>
      <translation>影像資料夾</translation>
    </message>
    <message>
      <source>GStreamer pipeline</source>
      <translation>GStreamer 管線</translation>
    </message>
    <message>
      <source>Recorded run (replay)</source>
      <translation>記錄的執行（重播）</translation>
    </message>
    <message>
      <source>Frames from</source>
      <translation>影像來源</translation>
    </message>
    <message>
      <source>Browse…</source>
      <translation>瀏覽…</translation>
    </message>
    <message>
      <source>Scenario</source>
      <translation>情境</translation>
    </message>
    <message>
      <source>Scenarios (*.yaml *.yml)</source>
      <translation>情境（*.yaml *.yml）</translation>
    </message>
    <message>
      <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</source>
      <translation>影片（*.avi *.mp4 *.mkv *.mov *.webm）;;所有檔案（*）</translation>
    </message>
    <message>
      <source>Simulated robot</source>
      <translation>模擬機器人</translation>
    </message>
    <message>
      <source>No robot (watch only; replays use the recorded joints)</source>
      <translation>無機器人（僅觀看；重播使用記錄的關節角）</translation>
    </message>
    <message>
      <source>Serial port</source>
      <translation>序列埠</translation>
    </message>
    <message>
      <source>Robot</source>
      <translation>機器人</translation>
    </message>
    <message>
      <source>Folder</source>
      <translation>資料夾</translation>
    </message>
    <message>
      <source>File</source>
      <translation>檔案</translation>
    </message>
    <message>
      <source>Scenario file not found: %1</source>
      <translation>找不到情境檔：%1</translation>
    </message>
    <message>
      <source>Video file not found: %1</source>
      <translation>找不到影片檔：%1</translation>
    </message>
    <message>
      <source>Image folder not found: %1</source>
      <translation>找不到影像資料夾：%1</translation>
    </message>
    <message>
      <source>Not a run folder (no telemetry.csv): %1</source>
      <translation>不是執行資料夾（沒有 telemetry.csv）：%1</translation>
    </message>
    <message>
      <source>Enter a GStreamer pipeline ending in appsink</source>
      <translation>請輸入以 appsink 結尾的 GStreamer 管線</translation>
    </message>
    <message>
      <source>The simulated robot drives the simulator only: choose no robot or a serial port</source>
      <translation>模擬機器人只能驅動模擬器：請選擇無機器人或序列埠</translation>
    </message>
    <message>
      <source>Choose the robot's serial port</source>
      <translation>請選擇機器人的序列埠</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::StatusPanel</name>
    <message>
      <source>Active behaviour and control status</source>
      <translation>目前行為與控制狀態</translation>
    </message>
    <message>
      <source>Camera frame rate (frames dropped so far)</source>
      <translation>攝影機影格率（至今丟棄的影像）</translation>
    </message>
    <message>
      <source>Engine tick rate</source>
      <translation>引擎週期速率</translation>
    </message>
    <message>
      <source>Frame capture to command sent: median and 95th percentile over the last %1 ticks</source>
      <translation>從擷取影像到送出命令：最近 %1 個週期的中位數與第 95 百分位數</translation>
    </message>
    <message>
      <source>Condition number of the matrix the control law inverts</source>
      <translation>控制律所反算矩陣的條件數</translation>
    </message>
    <message>
      <source>Robot link state</source>
      <translation>機器人連線狀態</translation>
    </message>
    <message>
      <source>Recording</source>
      <translation>記錄中</translation>
    </message>
    <message>
      <source>Emergency stop</source>
      <translation>緊急停止</translation>
    </message>
    <message>
      <source>no robot</source>
      <translation>無機器人</translation>
    </message>
    <message>
      <source>%1 · %2 · t = %3 s · frame %4</source>
      <translation>%1 · %2 · t = %3 秒 · 第 %4 張</translation>
    </message>
    <message>
      <source>camera %1 fps</source>
      <translation>攝影機 %1 fps</translation>
    </message>
    <message>
      <source> (%1 dropped)</source>
      <translation>（丟棄 %1）</translation>
    </message>
    <message>
      <source>engine %1 Hz</source>
      <translation>引擎 %1 Hz</translation>
    </message>
    <message>
      <source>latency %1 / %2 ms</source>
      <translation>延遲 %1 / %2 毫秒</translation>
    </message>
    <message>
      <source>cond %1</source>
      <translation>條件數 %1</translation>
    </message>
    <message>
      <source>cond –</source>
      <translation>條件數 –</translation>
    </message>
    <message>
      <source>&lt;b style="color:#ffffff;background:#d0342c"&gt;&amp;nbsp;E-STOP&amp;nbsp;&lt;/b&gt;</source>
      <translation>&lt;b style="color:#ffffff;background:#d0342c"&gt;&amp;nbsp;緊急停止&amp;nbsp;&lt;/b&gt;</translation>
    </message>
    <message>
      <source>robot: &lt;b style="color:%1"&gt;%2&lt;/b&gt;</source>
      <translation>機器人：&lt;b style="color:%1"&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
      <source>&lt;b style="color:#d0342c"&gt;● REC&lt;/b&gt;</source>
      <translation>&lt;b style="color:#d0342c"&gt;● 記錄中&lt;/b&gt;</translation>
    </message>
    <message>
      <source>&lt;span style="color:#909090"&gt;○ rec&lt;/span&gt;</source>
      <translation>&lt;span style="color:#909090"&gt;○ 未記錄&lt;/span&gt;</translation>
    </message>
    <message>
      <source>Recording into %1</source>
      <translation>正在記錄至 %1</translation>
    </message>
    <message>
      <source>Robot line: %1 frames sent, %2 received, %3 bad, %4 dropped, %5 reconnects</source>
      <translation>機器人線路：已送出 %1 個訊框，收到 %2 個，錯誤 %3 個，丟棄 %4 個，重新連線 %5 次</translation>
    </message>
    <message>
      <source>How the run ended</source>
      <translation>執行的結束方式</translation>
    </message>
    <message>
      <source>&lt;b style="color:#b06000"&gt;◎ REC armed&lt;/b&gt;</source>
      <translation>&lt;b style="color:#b06000"&gt;◎ 錄製已預備&lt;/b&gt;</translation>
    </message>
    <message>
      <source>The next run records into %1 from its first tick</source>
      <translation>下一次執行將從第一個週期起錄製到 %1</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::app::TuningPanel</name>
    <message>
      <source>Far</source>
      <translation>遠距</translation>
    </message>
    <message>
      <source>Near</source>
      <translation>近距</translation>
    </message>
    <message>
      <source>Behaviour</source>
      <translation>行為</translation>
    </message>
    <message>
      <source>Vision</source>
      <translation>視覺</translation>
    </message>
    <message>
      <source>Defaults</source>
      <translation>預設值</translation>
    </message>
    <message>
      <source>Undo to start</source>
      <translation>還原至開始</translation>
    </message>
    <message>
      <source>Return to the values the run started with</source>
      <translation>回到執行開始時的數值</translation>
    </message>
    <message>
      <source>Reset to the default (%1)</source>
      <translation>重設為預設值（%1）</translation>
    </message>
    <message>
      <source>Reset every parameter to its default value (asks first)</source>
      <translation>將每個參數重設為預設值（會先詢問）</translation>
    </message>
    <message>
      <source>%1: %2</source>
      <translation>%1：%2</translation>
    </message>
    <message>
      <source>Every parameter is at its default already.</source>
      <translation>所有參數皆已是預設值。</translation>
    </message>
    <message>
      <source>Reset %1 parameters to their defaults?</source>
      <translation>要將 %1 個參數重設為預設值嗎？</translation>
    </message>
    <message>
      <source>defaults</source>
      <translation>預設值</translation>
    </message>
    <message>
      <source>undo to start</source>
      <translation>復原至開始時</translation>
    </message>
    <message>
      <source>on or off</source>
      <translation>開或關</translation>
    </message>
    <message>
      <source>one of: %1</source>
      <translation>其中之一：%1</translation>
    </message>
    <message>
      <source>%1 to %2 %3</source>
      <translation>%1 至 %2 %3</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::events</name>
    <message>
      <source>%1 -&gt; %2: %3</source>
      <translation>%1 → %2：%3</translation>
    </message>
    <message>
      <source>running</source>
      <translation>執行中</translation>
    </message>
    <message>
      <source>reached</source>
      <translation>到達</translation>
    </message>
    <message>
      <source>grasped</source>
      <translation>已夾取</translation>
    </message>
    <message>
      <source>missed</source>
      <translation>未夾到</translation>
    </message>
    <message>
      <source>gripper_timeout</source>
      <translation>夾爪逾時</translation>
    </message>
    <message>
      <source>target_lost</source>
      <translation>目標遺失</translation>
    </message>
    <message>
      <source>stopped</source>
      <translation>已停止</translation>
    </message>
    <message>
      <source>emergency stop</source>
      <translation>緊急停止</translation>
    </message>
    <message>
      <source>robot link lost</source>
      <translation>機器人連線中斷</translation>
    </message>
    <message>
      <source>joint fault</source>
      <translation>關節故障</translation>
    </message>
    <message>
      <source>no camera frame</source>
      <translation>無攝影機影像</translation>
    </message>
    <message>
      <source>stale camera frame</source>
      <translation>攝影機影像過時</translation>
    </message>
    <message>
      <source>obstacle at %1 m</source>
      <translation>障礙物在 %1 公尺處</translation>
    </message>
    <message>
      <source>drove %1 m: closing the gripper</source>
      <translation>已前進 %1 公尺：關閉夾爪</translation>
    </message>
    <message>
      <source>gripper closed on the target: grasped</source>
      <translation>夾爪夾住目標物：夾取成功</translation>
    </message>
    <message>
      <source>gripper closed empty: missed</source>
      <translation>夾爪空夾：未夾到</translation>
    </message>
    <message>
      <source>gripper did not close in time</source>
      <translation>夾爪未能及時關閉</translation>
    </message>
    <message>
      <source>near features seen for %1 frames</source>
      <translation>近距特徵已連續 %1 張影像可見</translation>
    </message>
    <message>
      <source>near features lost</source>
      <translation>近距特徵遺失</translation>
    </message>
    <message>
      <source>far features seen</source>
      <translation>看到遠距特徵</translation>
    </message>
    <message>
      <source>near feature error %1 px under the threshold</source>
      <translation>近距特徵誤差 %1 px，低於門檻</translation>
    </message>
    <message>
      <source>far feature error %1 px under the threshold; no near goal</source>
      <translation>遠距特徵誤差 %1 px，低於門檻；無近距目標</translation>
    </message>
    <message>
      <source>far goal reached</source>
      <translation>已到達遠距目標</translation>
    </message>
    <message>
      <source>searching</source>
      <translation>搜尋中</translation>
    </message>
    <message>
      <source>target not in view</source>
      <translation>目標不在視野內</translation>
    </message>
    <message>
      <source>no desired features</source>
      <translation>無期望特徵</translation>
    </message>
    <message>
      <source>target lost after the prediction time</source>
      <translation>超過預測時間，目標遺失</translation>
    </message>
    <message>
      <source>idle</source>
      <translation>閒置</translation>
    </message>
    <message>
      <source>search</source>
      <translation>搜尋</translation>
    </message>
    <message>
      <source>approach_far</source>
      <translation>遠距接近</translation>
    </message>
    <message>
      <source>approach_near</source>
      <translation>近距接近</translation>
    </message>
    <message>
      <source>grasp</source>
      <translation>夾取</translation>
    </message>
    <message>
      <source>avoid</source>
      <translation>避障</translation>
    </message>
    <message>
      <source>safety</source>
      <translation>安全</translation>
    </message>
    <message>
      <source>done</source>
      <translation>完成</translation>
    </message>
    <message>
      <source>held until Start</source>
      <translation>保持靜止直到按下「開始」</translation>
    </message>
    <message>
      <source>the drive began %1 s after its command (the latency)</source>
      <translation>前進在指令後 %1 秒才開始（延遲）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::plot</name>
    <message>
      <source>no chart to save to %1</source>
      <translation>沒有可儲存至 %1 的圖表</translation>
    </message>
    <message>
      <source>bad figure size %1x%2 for %3</source>
      <translation>%3 的圖尺寸 %1x%2 不正確</translation>
    </message>
    <message>
      <source>saving %1 needs a QApplication (use QT_QPA_PLATFORM=offscreen when headless)</source>
      <translation>儲存 %1 需要 QApplication（無顯示器時請使用 QT_QPA_PLATFORM=offscreen）</translation>
    </message>
    <message>
      <source>cannot write %1</source>
      <translation>無法寫入 %1</translation>
    </message>
    <message>
      <source>no ticks in the run: no figures written</source>
      <translation>執行中沒有任何週期：未寫出圖</translation>
    </message>
    <message>
      <source>cannot create the figure folder %1</source>
      <translation>無法建立圖資料夾 %1</translation>
    </message>
    <message>
      <source>idle</source>
      <translation>閒置</translation>
    </message>
    <message>
      <source>search</source>
      <translation>搜尋</translation>
    </message>
    <message>
      <source>approach far</source>
      <translation>遠距接近</translation>
    </message>
    <message>
      <source>approach near</source>
      <translation>近距接近</translation>
    </message>
    <message>
      <source>grasp</source>
      <translation>夾取</translation>
    </message>
    <message>
      <source>avoid</source>
      <translation>避障</translation>
    </message>
    <message>
      <source>safety</source>
      <translation>安全</translation>
    </message>
    <message>
      <source>done</source>
      <translation>完成</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::plot::TickChart</name>
    <message>
      <source>Velocity commands</source>
      <translation>速度命令</translation>
    </message>
    <message>
      <source>Robot path (top view)</source>
      <translation>機器人路徑（俯視）</translation>
    </message>
    <message>
      <source>Feature error</source>
      <translation>特徵誤差</translation>
    </message>
    <message>
      <source>start</source>
      <translation>起點</translation>
    </message>
    <message>
      <source>time (s)</source>
      <translation>時間（秒）</translation>
    </message>
    <message>
      <source>x, lateral (m)</source>
      <translation>x，橫向（m）</translation>
    </message>
    <message>
      <source>path</source>
      <translation>路徑</translation>
    </message>
    <message>
      <source>target</source>
      <translation>目標</translation>
    </message>
    <message>
      <source>angle (°)</source>
      <translation>角度（°）</translation>
    </message>
    <message>
      <source>error (px)</source>
      <translation>誤差（px）</translation>
    </message>
    <message>
      <source>far TL</source>
      <translation>遠 左上</translation>
    </message>
    <message>
      <source>far BR</source>
      <translation>遠 右下</translation>
    </message>
    <message>
      <source>near TL</source>
      <translation>近 左上</translation>
    </message>
    <message>
      <source>near BR</source>
      <translation>近 右下</translation>
    </message>
    <message>
      <source>goal far</source>
      <translation>目標 遠</translation>
    </message>
    <message>
      <source>goal near</source>
      <translation>目標 近</translation>
    </message>
    <message>
      <source>v_B (m/s)</source>
      <translation>v_B (m/s)</translation>
    </message>
    <message>
      <source>v_B</source>
      <translation>v_B</translation>
    </message>
    <message>
      <source>ω_B</source>
      <translation>ω_B</translation>
    </message>
    <message>
      <source>θ1</source>
      <translation>θ1</translation>
    </message>
    <message>
      <source>θ2</source>
      <translation>θ2</translation>
    </message>
    <message>
      <source>tilt</source>
      <translation>傾角</translation>
    </message>
    <message>
      <source>tilt goal</source>
      <translation>目標傾角</translation>
    </message>
    <message>
      <source>heading</source>
      <translation>航向</translation>
    </message>
    <message>
      <source>depth (m)</source>
      <translation>深度 (m)</translation>
    </message>
    <message>
      <source>z1 est.</source>
      <translation>z1 估計</translation>
    </message>
    <message>
      <source>z2 est.</source>
      <translation>z2 估計</translation>
    </message>
    <message>
      <source>z1 true</source>
      <translation>z1 真值</translation>
    </message>
    <message>
      <source>z2 true</source>
      <translation>z2 真值</translation>
    </message>
    <message>
      <source>‖f_d − f‖₁</source>
      <translation>‖f_d − f‖₁</translation>
    </message>
    <message>
      <source>dθ1</source>
      <translation>dθ1</translation>
    </message>
    <message>
      <source>dθ2</source>
      <translation>dθ2</translation>
    </message>
    <message>
      <source>time from the run's start (s)</source>
      <translation>自該次執行開始的時間（秒）</translation>
    </message>
    <message>
      <source>Features in the image</source>
      <translation>影像中的特徵</translation>
    </message>
    <message>
      <source>Arm joints and tilt</source>
      <translation>手臂關節與俯仰</translation>
    </message>
    <message>
      <source>Target depth</source>
      <translation>目標深度</translation>
    </message>
    <message>
      <source>u (px)</source>
      <translation>u（px）</translation>
    </message>
    <message>
      <source>v (px)</source>
      <translation>v（px）</translation>
    </message>
    <message>
      <source>ω, dθ (rad/s)</source>
      <translation>ω, dθ (rad/s)</translation>
    </message>
    <message>
      <source>z (m)</source>
      <translation>z（m）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::plot::TickChartView</name>
    <message>
      <source>Drag to zoom; right click or double click to follow the data again</source>
      <translation>拖曳以縮放；按右鍵或雙擊恢復跟隨資料</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::plot::VideoView</name>
    <message>
      <source>No video</source>
      <translation>無影像</translation>
    </message>
    <message>
      <source>target ID %1</source>
      <translation>目標編號 %1</translation>
    </message>
    <message>
      <source>depth %1 m (estimated)</source>
      <translation>深度 %1 m（估測）</translation>
    </message>
    <message>
      <source>behaviour: %1</source>
      <translation>行為：%1</translation>
    </message>
    <message>
      <source>status: %1</source>
      <translation>狀態：%1</translation>
    </message>
    <message>
      <source>u %1  v %2  grey %3</source>
      <translation>u %1  v %2  灰階 %3</translation>
    </message>
    <message>
      <source>  RGB %1 %2 %3</source>
      <translation>  RGB %1 %2 %3</translation>
    </message>
    <message>
      <source>far</source>
      <translation>遠距</translation>
    </message>
    <message>
      <source>near</source>
      <translation>近距</translation>
    </message>
    <message>
      <source>Click the bottom-right corner of the %1 target</source>
      <translation>請點選%1目標的右下角</translation>
    </message>
    <message>
      <source>Click the top-left corner of the %1 target, or drag a rectangle (Esc cancels)</source>
      <translation>請點選%1目標的左上角，或拖曳出矩形（Esc 取消）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::robot::SerialLink</name>
    <message>
      <source>closed</source>
      <translation>已關閉</translation>
    </message>
    <message>
      <source>opening</source>
      <translation>開啟中</translation>
    </message>
    <message>
      <source>handshaking</source>
      <translation>交握中</translation>
    </message>
    <message>
      <source>streaming</source>
      <translation>串流中</translation>
    </message>
    <message>
      <source>lost</source>
      <translation>已中斷</translation>
    </message>
    <message>
      <source>reconnecting</source>
      <translation>重新連線中</translation>
    </message>
    <message>
      <source>unknown</source>
      <translation>未知</translation>
    </message>
    <message numerus="yes">
      <source>RX %n bad frame(s) skipped</source>
      <translation>
        <numerusform>RX 略過 %n 個錯誤訊框</numerusform>
      </translation>
    </message>
    <message>
      <source>refused</source>
      <translation>已拒絕</translation>
    </message>
    <message>
      <source>no such device</source>
      <translation>沒有此裝置</translation>
    </message>
    <message>
      <source>permission denied (another program has it open, or you are not in the dialout group)</source>
      <translation>權限不足（另一個程式正在使用，或您不在 dialout 群組中）</translation>
    </message>
    <message>
      <source>already open</source>
      <translation>已開啟</translation>
    </message>
    <message>
      <source>the device went away (unplugged, or the robot closed the line)</source>
      <translation>裝置已消失（被拔除，或機器人關閉了線路）</translation>
    </message>
    <message>
      <source>cannot write to the device</source>
      <translation>無法寫入裝置</translation>
    </message>
    <message>
      <source>cannot read from the device</source>
      <translation>無法從裝置讀取</translation>
    </message>
    <message>
      <source>the device does not support these settings</source>
      <translation>裝置不支援這些設定</translation>
    </message>
    <message>
      <source>timed out</source>
      <translation>逾時</translation>
    </message>
    <message>
      <source>not open</source>
      <translation>未開啟</translation>
    </message>
    <message>
      <source>unknown error</source>
      <translation>未知錯誤</translation>
    </message>
    <message>
      <source>%1: %2 (%3)</source>
      <translation>%1：%2（%3）</translation>
    </message>
    <message>
      <source>the robot speaks protocol v%1, this host v%2: update the robot's firmware (docs/protocol.md)</source>
      <translation>機器人使用協定 v%1，本主機為 v%2：請更新機器人的韌體（docs/protocol.md）</translation>
    </message>
    <message>
      <source>another robot answered on %1: "%2" #%3, where "%4" #%5 was driven; connect again to accept it</source>
      <translation>%1 上回應的是另一台機器人：「%2」#%3，先前操控的是「%4」#%5；重新連線以接受它</translation>
    </message>
    <message>
      <source>the robot sends its state every %1 ms; this host needs one at least every %2 ms (a third of link.watchdog_timeout, %3 ms) to watch the robot</source>
      <translation>機器人每 %1 毫秒傳送一次狀態；本主機至少需要每 %2 毫秒一次（link.watchdog_timeout %3 毫秒的三分之一）才能監看機器人</translation>
    </message>
    <message>
      <source>%1 = %2 rad, outside %3..%4</source>
      <translation>%1 = %2 rad，超出 %3..%4</translation>
    </message>
    <message>
      <source>%1 range readings where HelloAck announced %2</source>
      <translation>%1 筆距離讀數，但 HelloAck 宣告為 %2</translation>
    </message>
    <message>
      <source>range[%1] = %2 m</source>
      <translation>range[%1] = %2 m</translation>
    </message>
    <message>
      <source>time_us = %1 went back from %2</source>
      <translation>time_us = %1，自 %2 倒退</translation>
    </message>
    <message>
      <source>%1 jumped by %2 counts in %3 ms (at most %4 are plausible)</source>
      <translation>%1 在 %3 毫秒內跳動 %2 個計數（合理上限為 %4）</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::status</name>
    <message>
      <source>invalid_input</source>
      <translation>輸入無效</translation>
    </message>
    <message>
      <source>stopped_singular</source>
      <translation>奇異點停止</translation>
    </message>
    <message>
      <source>slowing_singular</source>
      <translation>近奇異點減速</translation>
    </message>
    <message>
      <source>joint_at_bound</source>
      <translation>關節達極限</translation>
    </message>
    <message>
      <source>saturated</source>
      <translation>速度飽和</translation>
    </message>
    <message>
      <source>ok</source>
      <translation>正常</translation>
    </message>
    <message>
      <source>Invalid input (NaN, infinity or bad depth): stopped</source>
      <translation>輸入無效（NaN、無限大或深度錯誤）：已停止</translation>
    </message>
    <message>
      <source>Stopped at a singularity of the feature Jacobian</source>
      <translation>於特徵雅可比矩陣的奇異點停止</translation>
    </message>
    <message>
      <source>Slowing near a singularity of the feature Jacobian</source>
      <translation>接近特徵雅可比矩陣的奇異點，減速中</translation>
    </message>
    <message>
      <source>An arm joint is at its bound: not commanded further</source>
      <translation>手臂關節已達極限：不再往該方向命令</translation>
    </message>
    <message>
      <source>Speed limit reached: command scaled, direction kept</source>
      <translation>達到速度上限：命令已縮放，方向不變</translation>
    </message>
    <message>
      <source>OK</source>
      <translation>正常</translation>
    </message>
  </context>
  <context>
    <name>visgrasp::params</name>
    <message>
      <source>Twist transform: exact (docs/control.md) or as printed in the thesis (2.27)</source>
      <translation>速度旋量轉換：精確（docs/control.md）或依論文所印（2.27）</translation>
    </message>
    <message>
      <source>Thesis law: slow down above this condition number</source>
      <translation>論文控制律：條件數高於此值時減速</translation>
    </message>
    <message>
      <source>Thesis law: stop above this condition number</source>
      <translation>論文控制律：條件數高於此值時停止</translation>
    </message>
    <message>
      <source>Approach far: control law (thesis = K J^-1 e, eq. 2.32)</source>
      <translation>遠距接近：控制律（thesis = K J^-1 e，式 2.32）</translation>
    </message>
    <message>
      <source>Approach far: gain on the base speed v_B</source>
      <translation>遠距接近：底盤速度 v_B 的增益</translation>
    </message>
    <message>
      <source>Approach far: gain on the base yaw rate w_B</source>
      <translation>遠距接近：底盤偏航角速度 w_B 的增益</translation>
    </message>
    <message>
      <source>Approach far: gain on the shoulder rate</source>
      <translation>遠距接近：肩關節角速度的增益</translation>
    </message>
    <message>
      <source>Approach far: gain on the elbow rate</source>
      <translation>遠距接近：肘關節角速度的增益</translation>
    </message>
    <message>
      <source>Approach far: adaptive gain, higher near convergence (vpAdaptiveGain)</source>
      <translation>遠距接近：自適應增益，接近收斂時較高（vpAdaptiveGain）</translation>
    </message>
    <message>
      <source>Approach far: adaptive gain at zero error over gain far from it</source>
      <translation>遠距接近：誤差為零時的自適應增益與遠離零時增益之比</translation>
    </message>
    <message>
      <source>Approach far: slope of the adaptive gain at zero error</source>
      <translation>遠距接近：誤差為零處自適應增益的斜率</translation>
    </message>
    <message>
      <source>Approach far: smooth start rate mu (0 = off): commands start at zero</source>
      <translation>遠距接近：平滑起步速率 mu（0 = 關閉）：命令由零開始</translation>
    </message>
    <message>
      <source>Approach far: largest damping, relative to the largest singular value</source>
      <translation>遠距接近：最大阻尼，相對於最大奇異值</translation>
    </message>
    <message>
      <source>Approach far: damping starts below this smallest-to-largest singular value ratio</source>
      <translation>遠距接近：最小與最大奇異值之比低於此值時開始阻尼</translation>
    </message>
    <message>
      <source>Approach far: weight of the camera-tilt row (augmented law)</source>
      <translation>遠距接近：攝影機俯仰列的權重（擴增控制律）</translation>
    </message>
    <message>
      <source>Approach far: feature error 1-norm at which the goal counts as reached</source>
      <translation>遠距接近：特徵誤差 1-範數低於此值即視為到達目標</translation>
    </message>
    <message>
      <source>Approach near: control law (thesis = K J^-1 e, eq. 2.32)</source>
      <translation>近距接近：控制律（thesis = K J^-1 e，式 2.32）</translation>
    </message>
    <message>
      <source>Approach near: gain on the base speed v_B</source>
      <translation>近距接近：底盤速度 v_B 的增益</translation>
    </message>
    <message>
      <source>Approach near: gain on the base yaw rate w_B</source>
      <translation>近距接近：底盤偏航角速度 w_B 的增益</translation>
    </message>
    <message>
      <source>Approach near: gain on the shoulder rate</source>
      <translation>近距接近：肩關節角速度的增益</translation>
    </message>
    <message>
      <source>Approach near: gain on the elbow rate</source>
      <translation>近距接近：肘關節角速度的增益</translation>
    </message>
    <message>
      <source>Approach near: adaptive gain, higher near convergence (vpAdaptiveGain)</source>
      <translation>近距接近：自適應增益，接近收斂時較高（vpAdaptiveGain）</translation>
    </message>
    <message>
      <source>Approach near: adaptive gain at zero error over gain far from it</source>
      <translation>近距接近：誤差為零時的自適應增益與遠離零時增益之比</translation>
    </message>
    <message>
      <source>Approach near: slope of the adaptive gain at zero error</source>
      <translation>近距接近：誤差為零處自適應增益的斜率</translation>
    </message>
    <message>
      <source>Approach near: smooth start rate mu (0 = off): commands start at zero</source>
      <translation>近距接近：平滑起步速率 mu（0 = 關閉）：命令由零開始</translation>
    </message>
    <message>
      <source>Approach near: largest damping, relative to the largest singular value</source>
      <translation>近距接近：最大阻尼，相對於最大奇異值</translation>
    </message>
    <message>
      <source>Approach near: damping starts below this smallest-to-largest singular value ratio</source>
      <translation>近距接近：最小與最大奇異值之比低於此值時開始阻尼</translation>
    </message>
    <message>
      <source>Approach near: weight of the camera-tilt row (augmented law)</source>
      <translation>近距接近：攝影機俯仰列的權重（擴增控制律）</translation>
    </message>
    <message>
      <source>Approach near: feature error 1-norm at which the goal counts as reached</source>
      <translation>近距接近：特徵誤差 1-範數低於此值即視為到達目標</translation>
    </message>
    <message>
      <source>Detector resolution: full (as given, 640x480) or thesis (downsampled to 160x120)</source>
      <translation>偵測器解析度：full（原樣，640x480）或 thesis（降取樣至 160x120）</translation>
    </message>
    <message>
      <source>Processing width in thesis mode</source>
      <translation>thesis 模式下的處理寬度</translation>
    </message>
    <message>
      <source>Binarisation: adaptive (local tile min/max) or global (one Otsu threshold)</source>
      <translation>二值化：adaptive（區塊局部最小/最大值）或 global（單一 Otsu 閾值）</translation>
    </message>
    <message>
      <source>Adaptive threshold tile size (input pixels; scaled down in thesis mode)</source>
      <translation>自適應閾值的區塊大小（輸入像素；thesis 模式下按比例縮小）</translation>
    </message>
    <message>
      <source>Adaptive threshold: a neighbourhood holds black and white when min &lt;= ratio x max</source>
      <translation>自適應閾值：當 min &lt;= ratio x max 時，鄰域同時含有黑與白</translation>
    </message>
    <message>
      <source>Least max-min grey range of a tile neighbourhood to set its own threshold</source>
      <translation>區塊鄰域自行設定閾值所需的最小灰階範圍（最大減最小）</translation>
    </message>
    <message>
      <source>Column step of the vertical code scans</source>
      <translation>垂直編碼掃描的行間距</translation>
    </message>
    <message>
      <source>Far code (3.3.1): allowed relative error of the ratio (V1+V2)/(V3+V4)</source>
      <translation>遠距編碼（3.3.1）：比值 (V1+V2)/(V3+V4) 容許的相對誤差</translation>
    </message>
    <message>
      <source>Far code: allowed relative difference between V1 and V5</source>
      <translation>遠距編碼：V1 與 V5 之間容許的相對差異</translation>
    </message>
    <message>
      <source>Corner SSD (3.1) on the 0/1 image: most mismatching pixels of 25 for a corner</source>
      <translation>二值影像上的角點 SSD（3.1）：25 個像素中角點最多容許的不符像素數</translation>
    </message>
    <message>
      <source>Near corners: most mismatching pixels of 25 (the bar's edges curve up close)</source>
      <translation>近距角點：25 個像素中最多容許的不符像素數（近看時條紋邊緣會彎曲）</translation>
    </message>
    <message>
      <source>Corner SSD search radius around a scanned edge</source>
      <translation>在掃描到的邊緣周圍進行角點 SSD 搜尋的半徑</translation>
    </message>
    <message>
      <source>Straight-side check: a band ends where the grey leaves its level by this fraction of the pattern's black-white contrast</source>
      <translation>直邊檢查：灰階偏離其水準超過圖樣黑白對比的此一比例時，色帶即結束</translation>
    </message>
    <message>
      <source>Near: the bar's end columns must be black within this fraction of the way from the bar's middle black to the threshold</source>
      <translation>近距：條紋兩端的行必須為黑，容許範圍為由條紋中段黑色到閾值之間的此一比例</translation>
    </message>
    <message>
      <source>Far pair choice (3.3.1): allowed relative error of width/height</source>
      <translation>遠距配對選擇（3.3.1）：寬/高容許的相對誤差</translation>
    </message>
    <message>
      <source>Near pair choice (3.3.2): allowed relative error of the V3 box's width/height</source>
      <translation>近距配對選擇（3.3.2）：V3 方框寬/高容許的相對誤差</translation>
    </message>
    <message>
      <source>Far features are searched up to this camera-to-can distance (wider patterns only)</source>
      <translation>攝影機到罐子的距離在此值以內才搜尋遠距特徵（僅較寬的圖樣）</translation>
    </message>
    <message>
      <source>Near features are searched up to this camera-to-can distance (wider bars only)</source>
      <translation>攝影機到罐子的距離在此值以內才搜尋近距特徵（僅較寬的條紋）</translation>
    </message>
    <message>
      <source>Near check (3.3.2): stripe edges of two row codes agree within this x bar width</source>
      <translation>近距檢查（3.3.2）：兩列編碼的條紋邊緣須在此值 x 條紋寬度內一致</translation>
    </message>
    <message>
      <source>Near ID: allowed relative error of the measured stripe count</source>
      <translation>近距 ID：量得條紋數容許的相對誤差</translation>
    </message>
    <message>
      <source>Smallest pattern height searched</source>
      <translation>搜尋的最小圖樣高度</translation>
    </message>
    <message>
      <source>Smallest V3 bar height searched</source>
      <translation>搜尋的最小 V3 條紋高度</translation>
    </message>
    <message>
      <source>Scanned columns a pattern must span</source>
      <translation>圖樣必須跨越的掃描行數</translation>
    </message>
    <message>
      <source>Far: when nothing is found, look again with each tile's threshold from its own column first (a can lit from one side)</source>
      <translation>遠距：一無所獲時再看一次，每個分塊的門檻先取自其所在的直行（側光照射的罐子）</translation>
    </message>
    <message>
      <source>Sub-pixel corner refinement</source>
      <translation>次像素角點精修</translation>
    </message>
    <message>
      <source>Depth from width: exact cylinder silhouettes, or the thesis's x' = x d / d' (3.2)</source>
      <translation>由寬度求深度：精確的圓柱輪廓，或論文的 x' = x d / d'（3.2）</translation>
    </message>
    <message>
      <source>Target ID to servo to (-1: any ID)</source>
      <translation>要伺服追蹤的目標物 ID（-1：任一 ID）</translation>
    </message>
    <message>
      <source>Approach near takes over after the near features are seen this many frames</source>
      <translation>近距特徵連續出現此幀數後，由近距接近接手</translation>
    </message>
    <message>
      <source>Approach far takes back over after the near features are missed this many frames</source>
      <translation>近距特徵連續遺失此幀數後，由遠距接近收回</translation>
    </message>
    <message>
      <source>When the features are lost, keep servoing on predicted features this long</source>
      <translation>特徵遺失時，以預測的特徵繼續伺服此段時間</translation>
    </message>
    <message>
      <source>When the target is lost, turn in place to find it</source>
      <translation>目標物遺失時，原地旋轉尋找</translation>
    </message>
    <message>
      <source>Turn rate while searching</source>
      <translation>搜尋時的旋轉角速度</translation>
    </message>
    <message>
      <source>Safety stops the robot when the newest frame is older than this</source>
      <translation>最新影像早於此時間時，安全機制停止機器人</translation>
    </message>
    <message>
      <source>Avoid: a range reading below this stops the robot (0 = off)</source>
      <translation>避障：距離讀值低於此值時停止機器人（0 = 關閉）</translation>
    </message>
    <message>
      <source>Avoid: stop, or turn away in place</source>
      <translation>避障：停止，或原地轉開</translation>
    </message>
    <message>
      <source>Avoid: turn rate</source>
      <translation>避障：旋轉角速度</translation>
    </message>
    <message>
      <source>Feed the target's own image motion forward (tracks a moving target)</source>
      <translation>將目標物自身的影像運動前饋（追蹤移動的目標物）</translation>
    </message>
    <message>
      <source>Time constant of the target image-motion estimate</source>
      <translation>目標物影像運動估計的時間常數</translation>
    </message>
    <message>
      <source>Servo to this target ID only (-1: any)</source>
      <translation>只伺服追蹤此目標物 ID（-1：任一）</translation>
    </message>
    <message>
      <source>Known time from a frame's capture to its command reaching the motors: the approach servos from where the features will be by then, the grasp counts the forward drive still on its way</source>
      <translation>已知的從影像擷取到其命令到達馬達的時間：接近時依特徵屆時的位置伺服，抓取時會計入仍在途中的前進量</translation>
    </message>
    <message>
      <source>Grasp: drive forward this far (odometry and the commands on their way) before closing</source>
      <translation>抓取：閉合前先前進此距離（里程計加上途中的命令）</translation>
    </message>
    <message>
      <source>Grasp: forward speed</source>
      <translation>抓取：前進速度</translation>
    </message>
    <message>
      <source>Grasp: the gripper must report closed within this time</source>
      <translation>抓取：夾爪必須在此時間內回報已閉合</translation>
    </message>
  </context>
</TS>
