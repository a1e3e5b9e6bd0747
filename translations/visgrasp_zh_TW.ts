<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_TW">
<context>
    <name>QObject</name>
    <message>
        <source>%1: %2.%3 must be a list of 4 pixel coordinates [u1, v1, u2, v2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2.%3 holds a value that is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot append the desired features (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: write failed (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not a valid YAML file (%2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::CalibrationDialog</name>
    <message>
        <source>Camera calibration and depth reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;ol&gt;&lt;li&gt;Stand the target upright in front of the camera, facing it, the camera level.&lt;/li&gt;&lt;li&gt;Measure the distance from the camera&apos;s lens to the target&apos;s axis (the can&apos;s centre line) and enter it below.&lt;/li&gt;&lt;li&gt;Check on the video that the far features (both corners) are detected.&lt;/li&gt;&lt;li&gt;Press &lt;b&gt;Capture&lt;/b&gt;: lx and ly follow from the corners&apos; image size (3.4, 3.5); the detected depth is compared with the distance.&lt;/li&gt;&lt;li&gt;Apply to the engine, or save a camera file.&lt;/li&gt;&lt;/ol&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera to target axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply to engine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save camera file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save camera file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>YAML (*.yaml *.yml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No frame yet: start the source first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The far features are not detected in the current frame.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No target specification is configured.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This view cannot be used (corners too close, or the target too near).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;lx&lt;/td&gt;&lt;td align=right&gt;&lt;b&gt;%1&lt;/b&gt; px&lt;/td&gt;&lt;td&gt;(now %2)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;ly&lt;/td&gt;&lt;td align=right&gt;&lt;b&gt;%3&lt;/b&gt; px&lt;/td&gt;&lt;td&gt;(now %4)&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;detected depth&lt;/td&gt;&lt;td align=right&gt;%5 cm&lt;/td&gt;&lt;td&gt;(axis at %6 cm, target %7)&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::DesiredPanel</name>
    <message>
        <source>Pick on image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the top-left then the bottom-right corner on the video, or drag a rectangle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture detection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the features detected in the current frame, with the current camera tilt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Far (approach far)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Near (approach near, grasp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Desired features are the image positions of the target&apos;s top-left and bottom-right corners when the robot is where it should stop. They are saved with the tuning profile.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture: no far features detected in the current frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Capture: no near features detected in the current frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;i&gt;not set&lt;/i&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1, %2) – (%3, %4) px, camera tilt %5°</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::MainWindow</name>
    <message>
        <source>visgrasp — visual servoing and grasping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>finished: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run finished: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>recording into %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>desired</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>desired features sent to the engine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tuning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Desired features</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load tuning profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Profiles (*.yaml *.yml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save tuning profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Source and robot…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open recorded &amp;run…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start the run (opens the source and the robot)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pause / resume (Space); the robot stops while paused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop the run and close the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>● Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record the run into a folder (frames, telemetry, events)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Record into folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop (Esc): zero velocity at once, latched</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Release emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load tuning profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save tuning profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export all plots…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera calibration…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera lx = %1 px, ly = %2 px applied</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Corner candidates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Far features</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Near features</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Error vectors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Info text (ID, depth, behaviour)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cursor pixel readout</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overlays</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The language changes at the next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Esc	emergency stop (anywhere in the application)
Ctrl+Shift+E	release the emergency stop
Space	pause / resume (replay: play / pause)
Ctrl+R	start
Left / Right	previous / next frame of a replay
Ctrl+O	source and robot
Ctrl+S	save the tuning profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About visgrasp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;visgrasp %1&lt;/b&gt;&lt;br&gt;Vision-guided grasping for a mobile manipulator (image-based visual servoing).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EMERGENCY STOP  (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>link</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>serial panel disconnected: the engine takes the port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 with robot %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>E-STOPPED — Ctrl+Shift+E to release</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>safety</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop: the robot is stopped. Release with Run ▸ Release emergency stop (Ctrl+Shift+E).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>emergency stop released</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>loaded %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open recorded run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulator: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replay: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>simulated robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::PlotsPanel</name>
    <message>
        <source>Pause plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Freeze the plots; data keep being collected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Axes follow the data again (drag a rectangle on a plot to zoom, right click to follow)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>whole run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rolling window of run time shown (0: the whole run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All plots into a folder…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::ReplayBar</name>
    <message>
        <source>Previous frame (Left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play / pause the replay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next frame (Right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seek: the engine replays the run up to the chosen frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replay speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>seeking frame %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no run loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame %1 / %2   %3 s / %4 s</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::SerialPanel</name>
    <message>
        <source>Serial device: pick one or type a path (e.g. /dev/ttyUSB0, a pty)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>even</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>odd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop bits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hardware (RTS/CTS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>software (XON/XOFF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flow control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Traffic (decoded frames)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monitor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot: %1, protocol v%2, %3 range sensors, state every %4 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>port error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot error %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect: choose a port and a baud rate first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Link: &lt;b style=&quot;color:%1&quot;&gt;%2&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;table&gt;&lt;tr&gt;&lt;td&gt;sent&lt;/td&gt;&lt;td align=right&gt;%1 frames&lt;/td&gt;&lt;td align=right&gt;%2 B&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;received&lt;/td&gt;&lt;td align=right&gt;%3 frames&lt;/td&gt;&lt;td align=right&gt;%4 B&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;CRC errors&lt;/td&gt;&lt;td align=right&gt;%5&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;resyncs&lt;/td&gt;&lt;td align=right&gt;%6&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;dropped&lt;/td&gt;&lt;td align=right&gt;%7&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;sequence gaps&lt;/td&gt;&lt;td align=right&gt;%8&lt;/td&gt;&lt;/tr&gt;&lt;tr&gt;&lt;td&gt;reconnects&lt;/td&gt;&lt;td align=right&gt;%9&lt;/td&gt;&lt;/tr&gt;&lt;/table&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::SourceDialog</name>
    <message>
        <source>Source and robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulator scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>GStreamer pipeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recorded run (replay)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frames from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenarios (*.yaml *.yml)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulated robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No robot (watch only; replays use the recorded joints)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Serial port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenario file not found: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Video file not found: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Image folder not found: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not a run folder (no telemetry.csv): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a GStreamer pipeline ending in appsink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulated robot drives the simulator only: choose no robot or a serial port</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the robot&apos;s serial port</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::StatusPanel</name>
    <message>
        <source>Active behaviour and control status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Camera frame rate (frames dropped so far)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Engine tick rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame capture to command sent: median and 95th percentile over the last %1 ticks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Condition number of the matrix the control law inverts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot link state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 · %2 · t = %3 s · frame %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera %1 fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (%1 dropped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>engine %1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>latency %1 / %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cond %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cond –</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&quot;color:#ffffff;background:#d0342c&quot;&gt;&amp;nbsp;E-STOP&amp;nbsp;&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>robot: &lt;b style=&quot;color:%1&quot;&gt;%2&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&quot;color:#d0342c&quot;&gt;● REC&lt;/b&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;span style=&quot;color:#909090&quot;&gt;○ rec&lt;/span&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recording into %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::app::TuningPanel</name>
    <message>
        <source>Far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Near</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Behaviour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Vision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset every parameter to its default value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo to start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Return to the values the run started with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset to the default (%1)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::plot</name>
    <message>
        <source>no chart to save to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bad figure size %1x%2 for %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>saving %1 needs a QApplication (use QT_QPA_PLATFORM=offscreen when headless)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no ticks in the run: no figures written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot create the figure folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>search</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>approach far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>approach near</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>grasp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>avoid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>safety</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>done</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::plot::TickChart</name>
    <message>
        <source>Feature trajectories (image plane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Velocity commands</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot path (top view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Arm joints and camera tilt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Target depth: estimated and true</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feature error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>u (px, right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v (px, down)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>far top-left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>far bottom-right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>near top-left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>near bottom-right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>desired far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>desired near</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>linear velocity (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angular velocity (rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>v_B (m/s, left axis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>w_B (rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dθ1 (rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dθ2 (rad/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>x, lateral (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z, forward (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ1 shoulder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>θ2 elbow</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>camera tilt θ1+θ2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>desired tilt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>base heading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>depth z (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated z1 (top-left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>estimated z2 (bottom-right)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true z1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true z2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>‖f_d − f‖₁ (px)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error (px, log scale)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error (px)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::plot::TickChartView</name>
    <message>
        <source>Drag to zoom; right click or double click to follow the data again</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::plot::VideoView</name>
    <message>
        <source>No video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>target ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>depth %1 m (estimated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>behaviour: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>status: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>u %1  v %2  grey %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>  RGB %1 %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>near</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the bottom-right corner of the %1 target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click the top-left corner of the %1 target, or drag a rectangle (Esc cancels)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>visgrasp::robot::SerialLink</name>
    <message>
        <source>closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>opening</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>handshaking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>streaming</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>RX %n bad frame(s) skipped</source>
        <translation type="unfinished">
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>robot speaks protocol v%1, this host v%2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
