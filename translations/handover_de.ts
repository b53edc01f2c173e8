<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>Announcement</name>
    <message>
        <source>Please hold the object out to me.</source>
        <translation>Bitte reichen Sie mir den Gegenstand.</translation>
    </message>
    <message>
        <source>I see it. Please keep your hand still.</source>
        <translation>Ich sehe ihn. Bitte halten Sie die Hand still.</translation>
    </message>
    <message>
        <source>I have it. You can let go.</source>
        <translation>Ich habe ihn. Sie können jetzt loslassen.</translation>
    </message>
    <message>
        <source>Thank you. I am putting it away.</source>
        <translation>Vielen Dank. Ich stelle ihn jetzt ab.</translation>
    </message>
    <message>
        <source>I am looking for the object.</source>
        <translation>Ich suche den Gegenstand.</translation>
    </message>
    <message>
        <source>I have the object. I am bringing it to you.</source>
        <translation>Ich habe den Gegenstand. Ich bringe ihn Ihnen.</translation>
    </message>
    <message>
        <source>Please hold out your open hand.</source>
        <translation>Bitte halten Sie Ihre offene Hand hin.</translation>
    </message>
    <message>
        <source>I see your hand. Please keep it still.</source>
        <translation>Ich sehe Ihre Hand. Bitte halten Sie sie still.</translation>
    </message>
    <message>
        <source>Here it is. Please take it.</source>
        <translation>Hier, bitte. Nehmen Sie ihn.</translation>
    </message>
    <message>
        <source>I am going back to my place.</source>
        <translation>Ich fahre zurück an meinen Platz.</translation>
    </message>
    <message>
        <source>Done.</source>
        <translation>Fertig.</translation>
    </message>
    <message>
        <source>Let me try again.</source>
        <translation>Ich versuche es noch einmal.</translation>
    </message>
    <message>
        <source>Stop. You are too close to me. I am moving back.</source>
        <translation>Halt. Sie sind mir zu nahe. Ich fahre zurück.</translation>
    </message>
    <message>
        <source>Stop. Your fingers are where I would grip. I will not close.</source>
        <translation>Halt. Ihre Finger sind im Greifbereich. Ich greife nicht zu.</translation>
    </message>
    <message>
        <source>Stop. I touched something. I am moving back.</source>
        <translation>Halt. Ich habe etwas berührt. Ich fahre zurück.</translation>
    </message>
    <message>
        <source>I cannot see you any more. I am stopping.</source>
        <translation>Ich kann Sie nicht mehr sehen. Ich halte an.</translation>
    </message>
    <message>
        <source>The connection to the robot is lost. Stopped.</source>
        <translation>Die Verbindung zum Roboter ist unterbrochen. Angehalten.</translation>
    </message>
    <message>
        <source>Emergency stop. The robot has stopped.</source>
        <translation>Not-Halt. Der Roboter steht still.</translation>
    </message>
    <message>
        <source>Cancelled. I am stopping.</source>
        <translation>Abgebrochen. Ich halte an.</translation>
    </message>
    <message>
        <source>This is taking too long. I am stopping.</source>
        <translation>Das dauert zu lange. Ich halte an.</translation>
    </message>
    <message>
        <source>I could not hold the object. I am stopping.</source>
        <translation>Ich konnte den Gegenstand nicht festhalten. Ich halte an.</translation>
    </message>
    <message>
        <source>I cannot grip this object. I am stopping.</source>
        <translation>Diesen Gegenstand kann ich nicht greifen. Ich halte an.</translation>
    </message>
    <message>
        <source>I cannot find it. I am stopping.</source>
        <translation>Ich kann es nicht finden. Ich halte an.</translation>
    </message>
</context>
<context>
    <name>ConsoleOptions</name>
    <message>
        <source>Operator console of the handover robot: hands objects to a person&apos;s hand and takes them from it. Runs on the embedded simulation by default.</source>
        <translation>Bedienkonsole des Übergaberoboters: Er reicht einem Menschen Gegenstände in die Hand und nimmt sie ihm ab. Läuft standardmäßig mit der eingebauten Simulation.</translation>
    </message>
</context>
<context>
    <name>Phase</name>
    <message>
        <source>raise</source>
        <translation>Arm heben</translation>
    </message>
    <message>
        <source>find-object</source>
        <translation>Gegenstand suchen</translation>
    </message>
    <message>
        <source>close</source>
        <translation>Zugreifen</translation>
    </message>
    <message>
        <source>lift</source>
        <translation>Anheben</translation>
    </message>
    <message>
        <source>release</source>
        <translation>Loslassen</translation>
    </message>
    <message>
        <source>home</source>
        <translation>Zur Grundstellung</translation>
    </message>
    <message>
        <source>over-object</source>
        <translation>Über den Gegenstand</translation>
    </message>
    <message>
        <source>touch-object</source>
        <translation>Gegenstand antasten</translation>
    </message>
    <message>
        <source>to-object</source>
        <translation>Zum Gegenstand</translation>
    </message>
    <message>
        <source>approach-object</source>
        <translation>Gegenstand anfahren</translation>
    </message>
    <message>
        <source>to-human</source>
        <translation>Zum Menschen</translation>
    </message>
    <message>
        <source>find-hand</source>
        <translation>Hand suchen</translation>
    </message>
    <message>
        <source>track-hand</source>
        <translation>Hand folgen</translation>
    </message>
    <message>
        <source>over-palm</source>
        <translation>Über die Hand</translation>
    </message>
    <message>
        <source>onto-palm</source>
        <translation>Auf die Hand</translation>
    </message>
    <message>
        <source>wait-take</source>
        <translation>Warten aufs Nehmen</translation>
    </message>
    <message>
        <source>back-off</source>
        <translation>Zurückziehen</translation>
    </message>
    <message>
        <source>track-object</source>
        <translation>Gegenstand folgen</translation>
    </message>
    <message>
        <source>approach</source>
        <translation>Annähern</translation>
    </message>
    <message>
        <source>wait-release</source>
        <translation>Warten aufs Loslassen</translation>
    </message>
    <message>
        <source>carry</source>
        <translation>Tragen</translation>
    </message>
    <message>
        <source>put-down</source>
        <translation>Abstellen</translation>
    </message>
    <message>
        <source>clear</source>
        <translation>Freifahren</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <source>let-go</source>
        <translation>Freigeben</translation>
    </message>
    <message>
        <source>back-away</source>
        <translation>Zurückweichen</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>done</source>
        <translation>Erledigt</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>Fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>handover::console::CameraPane</name>
    <message>
        <source>no image</source>
        <translation>kein Bild</translation>
    </message>
    <message>
        <source>%1  %2 fps</source>
        <translation>%1  %2 fps</translation>
    </message>
</context>
<context>
    <name>handover::console::ConnectionPane</name>
    <message>
        <source>Embedded simulation</source>
        <translation>Eingebaute Simulation</translation>
    </message>
    <message>
        <source>Scenario</source>
        <translation>Szenario</translation>
    </message>
    <message>
        <source>scenario&apos;s</source>
        <translation>aus dem Szenario</translation>
    </message>
    <message>
        <source>The simulation&apos;s random seed; the lowest value uses the scenario&apos;s</source>
        <translation>Zufallsstartwert der Simulation; der kleinste Wert übernimmt den des Szenarios</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>Startwert</translation>
    </message>
    <message>
        <source>Vision (cameras)</source>
        <translation>Bildverarbeitung (Kameras)</translation>
    </message>
    <message>
        <source>Ground truth (simulator)</source>
        <translation>Wahre Werte (Simulator)</translation>
    </message>
    <message>
        <source>Perception</source>
        <translation>Wahrnehmung</translation>
    </message>
    <message>
        <source>Real time (×1)</source>
        <translation>Echtzeit (×1)</translation>
    </message>
    <message>
        <source>×2</source>
        <translation>×2</translation>
    </message>
    <message>
        <source>×5</source>
        <translation>×5</translation>
    </message>
    <message>
        <source>As fast as possible</source>
        <translation>So schnell wie möglich</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Geschwindigkeit</translation>
    </message>
    <message>
        <source>Robot over TCP</source>
        <translation>Roboter über TCP</translation>
    </message>
    <message>
        <source>Host</source>
        <translation>Host</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Port</translation>
    </message>
    <message>
        <source>A real robot over TCP arrives in a later version.</source>
        <translation>Ein echter Roboter über TCP folgt in einer späteren Version.</translation>
    </message>
    <message>
        <source>No scenario found in the resources.</source>
        <translation>Kein Szenario in den Ressourcen gefunden.</translation>
    </message>
    <message>
        <source>%1, object %2, seed %3; expected: %4</source>
        <translation>%1, Gegenstand %2, Startwert %3; erwartet: %4</translation>
    </message>
    <message>
        <source>%1
%2</source>
        <translation>%1
%2</translation>
    </message>
    <message>
        <source>scenario&apos;s (%1)</source>
        <translation>aus dem Szenario (%1)</translation>
    </message>
    <message>
        <source>Cannot read this scenario: %1</source>
        <translation>Dieses Szenario ist nicht lesbar: %1</translation>
    </message>
    <message>
        <source>×%1</source>
        <translation>×%1</translation>
    </message>
</context>
<context>
    <name>handover::console::EngineSession</name>
    <message>
        <source>A task is already running: abort it first.</source>
        <translation>Es läuft schon eine Aufgabe: Bitte brechen Sie sie zuerst ab.</translation>
    </message>
</context>
<context>
    <name>handover::console::ForcePlot</name>
    <message>
        <source>Fx</source>
        <translation>Fx</translation>
    </message>
    <message>
        <source>Fy</source>
        <translation>Fy</translation>
    </message>
    <message>
        <source>Fz</source>
        <translation>Fz</translation>
    </message>
    <message>
        <source>|F|</source>
        <translation>|F|</translation>
    </message>
    <message>
        <source>Tx</source>
        <translation>Tx</translation>
    </message>
    <message>
        <source>Ty</source>
        <translation>Ty</translation>
    </message>
    <message>
        <source>Tz</source>
        <translation>Tz</translation>
    </message>
    <message>
        <source>force (N)</source>
        <translation>Kraft (N)</translation>
    </message>
    <message>
        <source>torque (N m)</source>
        <translation>Moment (N m)</translation>
    </message>
    <message>
        <source>close trigger %1 N</source>
        <translation>Greifauslöser %1 N</translation>
    </message>
    <message>
        <source>SF_force limit %1 N</source>
        <translation>SF_force-Grenze %1 N</translation>
    </message>
    <message>
        <source>Show torques</source>
        <translation>Momente zeigen</translation>
    </message>
</context>
<context>
    <name>handover::console::LogModel</name>
    <message>
        <source>info</source>
        <translation>Info</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schwere</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Ereignis</translation>
    </message>
</context>
<context>
    <name>handover::console::LogPane</name>
    <message>
        <source>All</source>
        <translation>Alle</translation>
    </message>
    <message>
        <source>Warnings and errors</source>
        <translation>Warnungen und Fehler</translation>
    </message>
    <message>
        <source>Errors only</source>
        <translation>Nur Fehler</translation>
    </message>
    <message>
        <source>Filter</source>
        <translation>Filter</translation>
    </message>
    <message>
        <source>Severity</source>
        <translation>Schwere</translation>
    </message>
    <message>
        <source>entered %1</source>
        <translation>Phase %1 begonnen</translation>
    </message>
    <message>
        <source>says: %1</source>
        <translation>sagt: %1</translation>
    </message>
    <message>
        <source>safety: %1</source>
        <translation>Sicherheit: %1</translation>
    </message>
</context>
<context>
    <name>handover::console::MainWindow</name>
    <message>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>Finished</source>
        <translation>Beendet</translation>
    </message>
    <message>
        <source>Handover console</source>
        <translation>Übergabekonsole</translation>
    </message>
    <message>
        <source>Eye-in-hand RGB</source>
        <translation>Handkamera RGB</translation>
    </message>
    <message>
        <source>Eye-in-hand depth</source>
        <translation>Handkamera Tiefe</translation>
    </message>
    <message>
        <source>Processed</source>
        <translation>Bildverarbeitung</translation>
    </message>
    <message>
        <source>Overview camera</source>
        <translation>Übersichtskamera</translation>
    </message>
    <message>
        <source>The overview camera exists in the simulation only</source>
        <translation>Die Übersichtskamera gibt es nur in der Simulation</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source>Force / torque</source>
        <translation>Kraft / Moment</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Bediener</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>NOT-HALT</translation>
    </message>
    <message>
        <source>Stop the robot at once (Esc, F12)</source>
        <translation>Roboter sofort anhalten (Esc, F12)</translation>
    </message>
    <message>
        <source>&amp;Task</source>
        <translation>&amp;Aufgabe</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>A&amp;nsicht</translation>
    </message>
    <message>
        <source>V&amp;oice</source>
        <translation>S&amp;timme</translation>
    </message>
    <message>
        <source>&amp;Mute</source>
        <translation>&amp;Stumm</translation>
    </message>
    <message>
        <source>Mute the robot&apos;s voice (Ctrl+M)</source>
        <translation>Stimme des Roboters stumm schalten (Strg+M)</translation>
    </message>
    <message>
        <source>The voice speaks %1 now; the window follows at the next start.</source>
        <translation>Die Stimme spricht jetzt %1; das Fenster folgt beim nächsten Start.</translation>
    </message>
    <message>
        <source>Cannot start: %1</source>
        <translation>Start nicht möglich: %1</translation>
    </message>
    <message>
        <source>A task is already running: pause or abort it first.</source>
        <translation>Es läuft schon eine Aufgabe: Bitte pausieren Sie sie zuerst oder brechen Sie sie ab.</translation>
    </message>
    <message>
        <source>Emergency stop: the robot was stopped.</source>
        <translation>Not-Halt: Der Roboter wurde angehalten.</translation>
    </message>
    <message>
        <source>Done in %1 s.</source>
        <translation>Fertig nach %1 s.</translation>
    </message>
    <message>
        <source>The task ended: %1 — %2</source>
        <translation>Die Aufgabe wurde beendet: %1 — %2</translation>
    </message>
</context>
<context>
    <name>handover::console::ParametersPane</name>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Vision</source>
        <translation>Bildverarbeitung</translation>
    </message>
    <message>
        <source>Vision status</source>
        <translation>Status der Bildverarbeitung</translation>
    </message>
    <message>
        <source>time_dif (ms)</source>
        <translation>time_dif (ms)</translation>
    </message>
    <message>
        <source>Target seen</source>
        <translation>Ziel gesehen</translation>
    </message>
    <message>
        <source>Target in image (px)</source>
        <translation>Ziel im Bild (px)</translation>
    </message>
    <message>
        <source>Target, camera (mm)</source>
        <translation>Ziel, Kamera (mm)</translation>
    </message>
    <message>
        <source>Target, world (mm)</source>
        <translation>Ziel, Welt (mm)</translation>
    </message>
    <message>
        <source>Hand in image (px)</source>
        <translation>Hand im Bild (px)</translation>
    </message>
    <message>
        <source>Hand, world (mm)</source>
        <translation>Hand, Welt (mm)</translation>
    </message>
    <message>
        <source>Graspable</source>
        <translation>Greifbar</translation>
    </message>
    <message>
        <source>Object width (mm)</source>
        <translation>Breite des Gegenstands (mm)</translation>
    </message>
    <message>
        <source>Tracking</source>
        <translation>Verfolgung</translation>
    </message>
    <message>
        <source>Step zone</source>
        <translation>Stufenzone</translation>
    </message>
    <message>
        <source>Visual error x, y (mm)</source>
        <translation>Bildfehler x, y (mm)</translation>
    </message>
    <message>
        <source>Speed scale</source>
        <translation>Geschwindigkeitsfaktor</translation>
    </message>
    <message>
        <source>Safety</source>
        <translation>Sicherheit</translation>
    </message>
    <message>
        <source>SF_body</source>
        <translation>SF_body</translation>
    </message>
    <message>
        <source>SF_hand</source>
        <translation>SF_hand</translation>
    </message>
    <message>
        <source>SF_force</source>
        <translation>SF_force</translation>
    </message>
    <message>
        <source>Trip</source>
        <translation>Auslösung</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>Grund</translation>
    </message>
    <message>
        <source>Body distance (mm)</source>
        <translation>Abstand zum Körper (mm)</translation>
    </message>
    <message>
        <source>Force / limit (N)</source>
        <translation>Kraft / Grenze (N)</translation>
    </message>
    <message>
        <source>Closing forbidden</source>
        <translation>Schließen verboten</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>TCP (mm / deg)</source>
        <translation>TCP (mm / Grad)</translation>
    </message>
    <message>
        <source>Grip width (mm)</source>
        <translation>Greiferöffnung (mm)</translation>
    </message>
    <message>
        <source>Grip force (N)</source>
        <translation>Greifkraft (N)</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
</context>
<context>
    <name>handover::console::PhaseStrip</name>
    <message>
        <source>To the human</source>
        <translation>Zum Menschen</translation>
    </message>
    <message>
        <source>From the human</source>
        <translation>Vom Menschen</translation>
    </message>
    <message>
        <source>Safe end</source>
        <translation>Sicheres Ende</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>Start (s)</source>
        <translation>Beginn (s)</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>Dauer (s)</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>retry</source>
        <translation>Wiederholung</translation>
    </message>
    <message>
        <source>Succeeded after %1 s</source>
        <translation>Erfolgreich nach %1 s</translation>
    </message>
    <message>
        <source>Failed after %1 s</source>
        <translation>Fehlgeschlagen nach %1 s</translation>
    </message>
    <message>
        <source>Failed after %1 s: %2</source>
        <translation>Fehlgeschlagen nach %1 s: %2</translation>
    </message>
    <message>
        <source>✓ %1</source>
        <translation>✓ %1</translation>
    </message>
    <message>
        <source>✗ %1</source>
        <translation>✗ %1</translation>
    </message>
</context>
<context>
    <name>handover::console::PlotWidget</name>
    <message>
        <source>time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
</context>
<context>
    <name>handover::console::ProcessedView</name>
    <message>
        <source>graspable</source>
        <translation>greifbar</translation>
    </message>
    <message>
        <source>not graspable</source>
        <translation>nicht greifbar</translation>
    </message>
    <message>
        <source>%1 (ID %2)</source>
        <translation>%1 (ID %2)</translation>
    </message>
    <message>
        <source>hand</source>
        <translation>Hand</translation>
    </message>
    <message>
        <source>nothing perceived yet</source>
        <translation>noch nichts erkannt</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>handover::console::TaskPanel</name>
    <message>
        <source>Task</source>
        <translation>Aufgabe</translation>
    </message>
    <message>
        <source>To the human (bring an object)</source>
        <translation>Zum Menschen (Gegenstand bringen)</translation>
    </message>
    <message>
        <source>From the human (take it, put it down)</source>
        <translation>Vom Menschen (abnehmen, abstellen)</translation>
    </message>
    <message>
        <source>Object</source>
        <translation>Gegenstand</translation>
    </message>
    <message>
        <source>Search by ID or name</source>
        <translation>Suche nach ID oder Name</translation>
    </message>
    <message>
        <source>Scenario&apos;s object</source>
        <translation>Gegenstand des Szenarios</translation>
    </message>
    <message>
        <source>Use the object the scenario names</source>
        <translation>Den im Szenario genannten Gegenstand verwenden</translation>
    </message>
    <message>
        <source>Target place</source>
        <translation>Zielort</translation>
    </message>
    <message>
        <source>Scenario&apos;s place</source>
        <translation>Ort des Szenarios</translation>
    </message>
    <message>
        <source>Use the place the scenario names</source>
        <translation>Den im Szenario genannten Ort verwenden</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <source>Start the chosen task (F5)</source>
        <translation>Gewählte Aufgabe starten (F5)</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Pause or resume the episode (F6)</source>
        <translation>Durchlauf pausieren oder fortsetzen (F6)</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Abort the episode: the robot ends safely and goes home (F8)</source>
        <translation>Durchlauf abbrechen: Der Roboter beendet sicher und fährt in die Grundstellung (F8)</translation>
    </message>
    <message>
        <source>Size (mm)</source>
        <translation>Größe (mm)</translation>
    </message>
    <message>
        <source>Mass (g)</source>
        <translation>Masse (g)</translation>
    </message>
    <message>
        <source>Graspable</source>
        <translation>Greifbar</translation>
    </message>
    <message>
        <source>Textured: found by its features (SIFT)</source>
        <translation>Texturiert: über Merkmale erkannt (SIFT)</translation>
    </message>
    <message>
        <source>Plain: found by its colour</source>
        <translation>Einfarbig: über die Farbe erkannt</translation>
    </message>
    <message>
        <source>⌀%1 × %2</source>
        <translation>⌀%1 × %2</translation>
    </message>
    <message>
        <source>%1 × %2 × %3</source>
        <translation>%1 × %2 × %3</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no: %1 mm wide</source>
        <translation>nein: %1 mm breit</translation>
    </message>
    <message>
        <source>Narrowest horizontal extent %1 mm; the open gripper takes up to %2 mm</source>
        <translation>Schmalste waagerechte Ausdehnung %1 mm; der offene Greifer fasst bis %2 mm</translation>
    </message>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Position (mm)</source>
        <translation>Position (mm)</translation>
    </message>
    <message>
        <source>Description</source>
        <translation>Beschreibung</translation>
    </message>
    <message>
        <source>%1, %2, %3</source>
        <translation>%1, %2, %3</translation>
    </message>
    <message>
        <source>no object &apos;%1&apos; in the object database</source>
        <translation>kein Gegenstand „%1“ in der Objektdatenbank</translation>
    </message>
    <message>
        <source>no place &apos;%1&apos; in the workcell</source>
        <translation>kein Ort „%1“ in der Arbeitszelle</translation>
    </message>
    <message>
        <source>unknown task &apos;%1&apos; (to-human or from-human)</source>
        <translation>unbekannte Aufgabe „%1“ (to-human oder from-human)</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>the scenario&apos;s object</source>
        <translation>den Gegenstand des Szenarios</translation>
    </message>
    <message>
        <source>the scenario&apos;s place</source>
        <translation>den Ort des Szenarios</translation>
    </message>
    <message>
        <source>Start brings %1 to the human.</source>
        <translation>Start bringt %1 zum Menschen.</translation>
    </message>
    <message>
        <source>Start takes %1 from the human and puts it on %2.</source>
        <translation>Start nimmt %1 vom Menschen entgegen und stellt ihn auf %2 ab.</translation>
    </message>
</context>
<context>
    <name>handover::console::TrackingErrorPlot</name>
    <message>
        <source>error x</source>
        <translation>Fehler x</translation>
    </message>
    <message>
        <source>error y</source>
        <translation>Fehler y</translation>
    </message>
    <message>
        <source>tcp speed</source>
        <translation>TCP-Geschwindigkeit</translation>
    </message>
    <message>
        <source>visual error (mm)</source>
        <translation>Bildfehler (mm)</translation>
    </message>
    <message>
        <source>tcp speed (mm/s)</source>
        <translation>TCP-Tempo (mm/s)</translation>
    </message>
    <message>
        <source>zone %1</source>
        <translation>Zone %1</translation>
    </message>
</context>
</TS>
