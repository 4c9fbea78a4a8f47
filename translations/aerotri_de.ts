<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Problem</name>
    <message>
        <location filename="../app/gui/problem_text.cc" line="11"/>
        <source>validation option: %1</source>
        <translation>Prüfoption: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="12"/>
        <source>no CRS (&apos;crs&apos; is empty)</source>
        <translation>kein Koordinatenreferenzsystem (&apos;crs&apos; ist leer)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="13"/>
        <source>unknown CRS: %1</source>
        <translation>unbekanntes Koordinatenreferenzsystem: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="14"/>
        <source>CRS cannot be transformed to WGS84: %1</source>
        <translation>Koordinatenreferenzsystem lässt sich nicht nach WGS84 transformieren: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="15"/>
        <source>no sensors</source>
        <translation>keine Sensoren</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="16"/>
        <source>no images</source>
        <translation>keine Bilder</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="17"/>
        <source>empty id</source>
        <translation>leere Kennung</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="18"/>
        <source>duplicate sensor id</source>
        <translation>doppelte Sensorkennung</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="19"/>
        <source>%1</source>
        <translation>%1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="20"/>
        <source>empty name</source>
        <translation>leerer Name</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="21"/>
        <source>duplicate image name (%1 images)</source>
        <translation>doppelter Bildname (%1 Bilder)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="22"/>
        <source>no sensor given</source>
        <translation>kein Sensor angegeben</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="23"/>
        <source>unknown sensor &apos;%1&apos;</source>
        <translation>unbekannter Sensor &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="24"/>
        <source>file not found: %1</source>
        <translation>Datei nicht gefunden: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="25"/>
        <source>is %1x%2 px but sensor &apos;%3&apos; is %4x%5</source>
        <translation>ist %1x%2 px, Sensor &apos;%3&apos; aber %4x%5</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="26"/>
        <source>unreadable: %1</source>
        <translation>nicht lesbar: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="27"/>
        <source>no GPS position</source>
        <translation>keine GPS-Position</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="28"/>
        <source>GPS %1 is %2</source>
        <translation>GPS %1 ist %2</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="29"/>
        <source>GPS height %1 m is outside the plausible range [%2, %3]</source>
        <translation>GPS-Höhe %1 m liegt außerhalb des plausiblen Bereichs [%2, %3]</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="30"/>
        <source>GPS longitude/latitude (%1, %2) out of range</source>
        <translation>GPS-Länge/-Breite (%1, %2) außerhalb des gültigen Bereichs</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="31"/>
        <source>GPS position cannot be transformed from %1: %2</source>
        <translation>GPS-Position lässt sich nicht aus %1 transformieren: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="32"/>
        <source>GPS sigma[%1] must be a positive number (got %2)</source>
        <translation>GPS-Sigma[%1] muss eine positive Zahl sein (ist %2)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="33"/>
        <source>attitude sigma[%1] must be a positive number (got %2)</source>
        <translation>Lage-Sigma[%1] muss eine positive Zahl sein (ist %2)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="34"/>
        <source>coordinate sigma[%1] must be a positive number (got %2)</source>
        <translation>Koordinaten-Sigma[%1] muss eine positive Zahl sein (ist %2)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="35"/>
        <source>attitude has no angles</source>
        <translation>Lage ohne Winkel</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="36"/>
        <source>attitude %1 is %2</source>
        <translation>Lagewinkel %1 ist %2</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="37"/>
        <source>attitude %1 = %2 deg is outside [-%3, %3]</source>
        <translation>Lagewinkel %1 = %2° liegt außerhalb von [-%3, %3]</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="38"/>
        <source>duplicate point id</source>
        <translation>doppelte Punktkennung</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="39"/>
        <source>coordinates (%1, %2, %3) are not all numbers</source>
        <translation>Koordinaten (%1, %2, %3) sind nicht alle Zahlen</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="40"/>
        <source>check point has 1 observation; it needs at least 2 to be intersected and checked</source>
        <translation>Kontrollpunkt hat 1 Beobachtung; zum Vorwärtsschnitt und zur Kontrolle braucht er mindestens 2</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="43"/>
        <source>check point has %1 observations; it needs at least 2 to be intersected and checked</source>
        <translation>Kontrollpunkt hat %1 Beobachtungen; zum Vorwärtsschnitt und zur Kontrolle braucht er mindestens 2</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="46"/>
        <source>GCP has no observations and is unused</source>
        <translation>Passpunkt hat keine Beobachtungen und bleibt unbenutzt</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="47"/>
        <source>names unknown image &apos;%1&apos;</source>
        <translation>nennt unbekanntes Bild &apos;%1&apos;</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="48"/>
        <source>the point is observed twice in this image</source>
        <translation>der Punkt ist in diesem Bild doppelt gemessen</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="49"/>
        <source>pixel coordinates (%1, %2) are not numbers</source>
        <translation>Pixelkoordinaten (%1, %2) sind keine Zahlen</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="50"/>
        <source>sigma_px must be positive (got %1)</source>
        <translation>sigma_px muss positiv sein (ist %1)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="51"/>
        <source>pixel (%1, %2) is outside the %3x%4 image</source>
        <translation>Pixel (%1, %2) liegt außerhalb des %3x%4-Bildes</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="52"/>
        <source>coverage check failed: %1</source>
        <translation>Abdeckungsprüfung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="53"/>
        <source>no focal length (f_px is %1): run needs one; set it with aerotri-cli new --sensor f_mm=F,pixel_um=P or --sensor f_px=F, or &quot;f_px&quot; of this sensor in project.json</source>
        <translation>keine Brennweite (f_px ist %1): der Lauf braucht eine; mit aerotri-cli new --sensor f_mm=F,pixel_um=P oder --sensor f_px=F setzen, oder &quot;f_px&quot; dieses Sensors in project.json</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="57"/>
        <source>%1 of %2 images with GPS have no attitude (e.g. &apos;%3&apos;): run leaves them out (no measured pose); add roll/pitch/yaw columns to the poses CSV (aerotri-cli new --poses CSV --attitude ypr-camera|rpy|opk), or create the project with aerotri-cli new, which derives priors from XMP gimbal angles or the strip heading</source>
        <translation>%1 von %2 Bildern mit GPS haben keine Lage (z. B. &apos;%3&apos;): der Lauf lässt sie aus (keine gemessene Orientierung); roll/pitch/yaw-Spalten in die Orientierungs-CSV aufnehmen (aerotri-cli new --poses CSV --attitude ypr-camera|rpy|opk) oder das Projekt mit aerotri-cli new anlegen, das Näherungswerte aus den XMP-Gimbalwinkeln oder der Streifenrichtung ableitet</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="63"/>
        <source>neither a DEM nor a ground height: run estimates the ground height from the first matches; to set it: aerotri-cli new --ground-height H or &quot;ground_plane_height&quot; in project.json</source>
        <translation>weder ein DGM noch eine Geländehöhe: der Lauf schätzt die Geländehöhe aus den ersten Zuordnungen; zum Setzen: aerotri-cli new --ground-height H oder &quot;ground_plane_height&quot; in project.json</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="54"/>
        <source>footprint not covered by the DEM %1 (%2 of its corner/centre points outside)</source>
        <translation>Bildfußabdruck nicht vom DGM %1 abgedeckt (%2 seiner Eck-/Mittelpunkte außerhalb)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="55"/>
        <source>%2 of the footprint lies outside the DEM %1 (the terrain there continues as a plane)</source>
        <translation>%2 des Bildfußabdrucks liegen außerhalb des DGM %1 (das Gelände wird dort als Ebene fortgesetzt)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="57"/>
        <source>footprint touches voids of the DEM %1 (%2 points; they will be filled)</source>
        <translation>Bildfußabdruck berührt Lücken des DGM %1 (%2 Punkte; sie werden aufgefüllt)</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="59"/>
        <source>DEM coverage cannot be checked: %1</source>
        <translation>DGM-Abdeckung kann nicht geprüft werden: %1</translation>
    </message>
    <message>
        <source>run settings: %1</source>
        <translation>Laufeinstellungen: %1</translation>
    </message>
    <message>
        <source>%1 = %2 is more than the %3 hardware threads of this computer (no faster, more memory)</source>
        <translation>%1 = %2 ist mehr als die %3 Hardware-Threads dieses Rechners (nicht schneller, mehr Speicher)</translation>
    </message>
    <message>
        <source>no calibration (focal length from EXIF, lens distortion unknown): run estimates the focal length and k1, k2; give the sensor&apos;s calibration if it has one</source>
        <translation>keine Kalibrierung (Brennweite aus EXIF, Objektivverzeichnung unbekannt): der Lauf schätzt die Brennweite sowie k1, k2; die Kalibrierung des Sensors angeben, falls es eine gibt</translation>
    </message>
    <message>
        <source>no calibration (focal length from EXIF, lens distortion unknown), and the settings keep it fixed (%1): expect errors of metres</source>
        <translation>keine Kalibrierung (Brennweite aus EXIF, Objektivverzeichnung unbekannt), und die Einstellungen halten sie fest (%1): Fehler von Metern zu erwarten</translation>
    </message>
    <message>
        <source>principal point (%1, %2) lies outside the %3x%4 image</source>
        <translation>Bildhauptpunkt (%1, %2) liegt außerhalb des %3x%4-Bildes</translation>
    </message>
    <message>
        <source>%1 GPS positions lie a little outside the area of use of %2 and are transformed anyway; check the CRS (first: image &apos;%3&apos;: %4)</source>
        <translation>%1 GPS-Positionen liegen knapp außerhalb des Gültigkeitsbereichs von %2 und werden trotzdem transformiert; bitte das Koordinatenreferenzsystem prüfen (erste: Bild &apos;%3&apos;: %4)</translation>
    </message>
    <message>
        <source>lies %1 km from the block of camera positions (%2 footprints of %3 m): its coordinates or their CRS are wrong</source>
        <translation>liegt %1 km vom Block der Kamerapositionen entfernt (%2 Bildfußabdrücke zu %3 m): seine Koordinaten oder deren KBS sind falsch</translation>
    </message>
    <message>
        <source>lies %1 km from the block of camera positions (%2 footprints of %3 m); its coordinates fit the block (%4 m off) as %5 coordinates: they were probably read as %6 (the project CRS); give the control file&apos;s CRS</source>
        <translation>liegt %1 km vom Block der Kamerapositionen entfernt (%2 Bildfußabdrücke zu %3 m); als %5-Koordinaten passen sie zum Block (%4 m daneben): sie wurden wohl als %6 (KBS des Projekts) gelesen; das KBS der Passpunktdatei angeben</translation>
    </message>
    <message>
        <source>lies %1 km from the block of camera positions (%2 footprints of %3 m); its coordinates fit the block (%4 m off) as %5 coordinates (the project CRS): they were probably converted from %6; correct the control file&apos;s CRS</source>
        <translation>liegt %1 km vom Block der Kamerapositionen entfernt (%2 Bildfußabdrücke zu %3 m); als %5-Koordinaten (KBS des Projekts) passen sie zum Block (%4 m daneben): sie wurden wohl aus %6 umgerechnet; das KBS der Passpunktdatei korrigieren</translation>
    </message>
    <message>
        <source>lies %1 km from the block of camera positions (%2 footprints of %3 m); its coordinates fit the block (%4 m off) as %5 coordinates read as %6 (the project CRS), or as %6 coordinates converted from %7: check the control file&apos;s CRS</source>
        <translation>liegt %1 km vom Block der Kamerapositionen entfernt (%2 Bildfußabdrücke zu %3 m); die Koordinaten passen zum Block (%4 m daneben) als %5-Koordinaten, gelesen als %6 (KBS des Projekts), oder als %6-Koordinaten, umgerechnet aus %7: das KBS der Passpunktdatei prüfen</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="63"/>
        <source>project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="63"/>
        <source>sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="64"/>
        <source>image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="64"/>
        <source>control point</source>
        <translation>Passpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="65"/>
        <source>observation</source>
        <translation>Beobachtung</translation>
    </message>
    <message>
        <location filename="../app/gui/problem_text.cc" line="65"/>
        <source>dem</source>
        <translation>DGM</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::AdjacencyMatrixView</name>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="127"/>
        <source>No view selection</source>
        <translation>Keine Bildauswahl</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="197"/>
        <source>%1 – %2
O_ij = %3 (%4 of %1, %5 of %2)
α_ij = %6°
click to inspect the pair</source>
        <translation>%1 – %2
O_ij = %3 (%4 von %1, %5 von %2)
α_ij = %6°
Klicken, um das Paar zu untersuchen</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="204"/>
        <source>%1 – %2: not selected</source>
        <translation>%1 – %2: nicht ausgewählt</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="205"/>
        <source> (selected under the other scene)</source>
        <translation> (in der anderen Szene ausgewählt)</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="222"/>
        <source>
added for connectivity: an image had fewer partners than required</source>
        <translation>
für den Zusammenhang hinzugefügt: ein Bild hatte weniger Partner als verlangt</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="224"/>
        <source>
added for connectivity: joins two otherwise separate parts of the block</source>
        <translation>
für den Zusammenhang hinzugefügt: verbindet zwei sonst getrennte Teile des Blocks</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::AdjustmentTab</name>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="78"/>
        <source>tie</source>
        <translation>Verknüpfung</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="80"/>
        <source>GCP</source>
        <translation>GCP</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="82"/>
        <location filename="../app/gui/adjustment_tab.cc" line="531"/>
        <source>CP</source>
        <translation>CP</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="167"/>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="169"/>
        <location filename="../app/gui/adjustment_tab.cc" line="578"/>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="171"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="173"/>
        <source>|r| [px]</source>
        <translation>|r| [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="175"/>
        <location filename="../app/gui/adjustment_tab.cc" line="391"/>
        <location filename="../app/gui/adjustment_tab.cc" line="396"/>
        <source>dx [px]</source>
        <translation>dx [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="177"/>
        <location filename="../app/gui/adjustment_tab.cc" line="392"/>
        <location filename="../app/gui/adjustment_tab.cc" line="397"/>
        <source>dy [px]</source>
        <translation>dy [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="179"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="201"/>
        <source>behind camera</source>
        <translation>hinter der Kamera</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="207"/>
        <source>inlier</source>
        <translation>gültig</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="207"/>
        <source>removed</source>
        <translation>entfernt</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="221"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="221"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="221"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="222"/>
        <source>norm</source>
        <translation>Betrag</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="223"/>
        <location filename="../app/gui/adjustment_tab.cc" line="243"/>
        <source>mean</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="223"/>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="223"/>
        <location filename="../app/gui/adjustment_tab.cc" line="243"/>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="224"/>
        <location filename="../app/gui/adjustment_tab.cc" line="243"/>
        <source>max</source>
        <translation>Max.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="224"/>
        <location filename="../app/gui/adjustment_tab.cc" line="244"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="242"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="242"/>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="287"/>
        <source>Reprojection [px]</source>
        <translation>Rückprojektion [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="288"/>
        <source>Check points [m]</source>
        <translation>Kontrollpunkte [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="289"/>
        <source>GCPs [m]</source>
        <translation>Passpunkte [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="309"/>
        <source>Per image (worst first)</source>
        <translation>Je Bild (schlechteste zuerst)</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="316"/>
        <source>Per observation (worst first)</source>
        <translation>Je Messung (schlechteste zuerst)</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="370"/>
        <source>Adjustment: not yet run. Run the pipeline (Run panel) or open a project whose workspace holds a run.</source>
        <translation>Ausgleichung: noch nicht gerechnet. Starten Sie die Verarbeitung (Bereich „Lauf“) oder öffnen Sie ein Projekt, dessen Arbeitsbereich einen Lauf enthält.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="376"/>
        <source>&lt;b&gt;Run %1&lt;/b&gt; (%2) — %3 images, %4 tie points, %5 observations, %6 outliers removed, σ0 = %7; matcher %8, scene %9</source>
        <translation>&lt;b&gt;Lauf %1&lt;/b&gt; (%2) — %3 Bilder, %4 Verknüpfungspunkte, %5 Messungen, %6 Ausreißer entfernt, σ0 = %7; Zuordnung %8, Szene %9</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="391"/>
        <source>Reprojection residual x</source>
        <translation>Rückprojektionsresiduum x</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="392"/>
        <source>Reprojection residual y</source>
        <translation>Rückprojektionsresiduum y</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="395"/>
        <source>Residual scatter</source>
        <translation>Streudiagramm der Residuen</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="420"/>
        <source>%1 observations; image y axis drawn upwards</source>
        <translation>%1 Messungen; Bild-y-Achse nach oben gezeichnet</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="427"/>
        <source>Mean residual per image tile</source>
        <translation>Mittleres Residuum je Bildkachel</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="428"/>
        <source>x [px]</source>
        <translation>x [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="429"/>
        <source>y [px] (down)</source>
        <translation>y [px] (nach unten)</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="455"/>
        <source>%1 x %2 tiles; largest mean %3 px, arrows x%4</source>
        <translation>%1 x %2 Kacheln; größtes Mittel %3 px, Pfeile x%4</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="465"/>
        <source>Radial residual dr against r</source>
        <translation>Radiales Residuum dr über r</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="466"/>
        <source>r: distance from the principal point [px]</source>
        <translation>r: Abstand vom Bildhauptpunkt [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="467"/>
        <source>dr [px]</source>
        <translation>dr [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="472"/>
        <source>mean dr</source>
        <translation>Mittel dr</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="475"/>
        <source>RMS dr</source>
        <translation>RMS dr</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="495"/>
        <source>Check point errors (plan view)</source>
        <translation>Kontrollpunktfehler (Grundriss)</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="496"/>
        <source>East [m]</source>
        <translation>Ost [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="497"/>
        <source>North [m]</source>
        <translation>Nord [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="532"/>
        <source>GCP (re-intersected)</source>
        <translation>Passpunkt (neu geschnitten)</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="538"/>
        <source>camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="544"/>
        <source>horizontal error vectors x%1 (largest %2 m)</source>
        <translation>horizontale Fehlervektoren x%1 (größter %2 m)</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="578"/>
        <source>Observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="578"/>
        <source>RMS [px]</source>
        <translation>RMS [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="579"/>
        <source>Max [px]</source>
        <translation>Max. [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="579"/>
        <source>Mean dx [px]</source>
        <translation>Mittel dx [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="579"/>
        <source>Mean dy [px]</source>
        <translation>Mittel dy [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="580"/>
        <source>Removed</source>
        <translation>Entfernt</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="389"/>
        <source>observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="389"/>
        <source>residuals</source>
        <translation>Residuen</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="389"/>
        <source>Gauss σ=%1</source>
        <translation>Gauß σ=%1</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="390"/>
        <source>Laplace b=%1</source>
        <translation>Laplace b=%1</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="390"/>
        <source>log-likelihood: Gauss %1, Laplace %2</source>
        <translation>Log-Likelihood: Gauß %1, Laplace %2</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="303"/>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>X (east)</source>
        <translation>X (Ost)</translation>
    </message>
    <message>
        <source>Y (north)</source>
        <translation>Y (Nord)</translation>
    </message>
    <message>
        <source>Z (up)</source>
        <translation>Z (Höhe)</translation>
    </message>
    <message>
        <source>%1: the mean %2 error %3 m lies %4 standard errors from zero (standard error %5 m over %6 points): a systematic offset rather than noise.</source>
        <translation>%1: der mittlere %2-Fehler %3 m liegt %4 Standardfehler von null entfernt (Standardfehler %5 m aus %6 Punkten): eher ein systematischer Versatz als Rauschen.</translation>
    </message>
    <message>
        <source>%1: the mean %2 error %3 m lies %4 standard errors from zero (standard error %5 m over %6 points; predicted sigma of the mean %7 m, with the error the points share through their cameras): a systematic offset rather than noise.</source>
        <translation>%1: der mittlere %2-Fehler %3 m liegt %4 Standardfehler von null entfernt (Standardfehler %5 m aus %6 Punkten; vorhergesagtes Sigma des Mittels %7 m, einschließlich des Fehlers, den die Punkte über ihre Kameras teilen): eher ein systematischer Versatz als Rauschen.</translation>
    </message>
    <message>
        <source>± SE</source>
        <translation>± SF</translation>
    </message>
    <message>
        <source>σ pred.</source>
        <translation>σ präd.</translation>
    </message>
    <message>
        <source>Standard error of the mean: sample standard deviation / √n</source>
        <translation>Standardfehler des Mittels: empirische Standardabweichung / √n</translation>
    </message>
    <message>
        <source>Predicted sigma of the error (RMS over the points), including the survey sigma of the known coordinates</source>
        <translation>Prädizierte Standardabweichung des Fehlers (RMS über die Punkte), einschließlich der Standardabweichung der vermessenen Koordinaten</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>Pass- und Kontrollpunkte</translation>
    </message>
    <message>
        <source>Check points</source>
        <translation>Kontrollpunkte</translation>
    </message>
    <message>
        <source>GCPs (re-intersected)</source>
        <translation>Passpunkte (neu geschnitten)</translation>
    </message>
    <message>
        <source>dX [m]</source>
        <translation>dX [m]</translation>
    </message>
    <message>
        <source>dY [m]</source>
        <translation>dY [m]</translation>
    </message>
    <message>
        <source>dZ [m]</source>
        <translation>dZ [m]</translation>
    </message>
    <message>
        <source>σX pred. [m]</source>
        <translation>σX präd. [m]</translation>
    </message>
    <message>
        <source>σY pred. [m]</source>
        <translation>σY präd. [m]</translation>
    </message>
    <message>
        <source>σZ pred. [m]</source>
        <translation>σZ präd. [m]</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::CompareRunsDialog</name>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="606"/>
        <source>Compare run %1 and run %2</source>
        <translation>Lauf %1 und Lauf %2 vergleichen</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="620"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="620"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="620"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="626"/>
        <source>norm</source>
        <translation>Betrag</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="628"/>
        <source>count</source>
        <translation>Anzahl</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="629"/>
        <source>x mean</source>
        <translation>x Mittel</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="630"/>
        <source>x std</source>
        <translation>x Std.-Abw.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="631"/>
        <source>x max</source>
        <translation>x Max.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="632"/>
        <source>y mean</source>
        <translation>y Mittel</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="633"/>
        <source>y std</source>
        <translation>y Std.-Abw.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="634"/>
        <source>y max</source>
        <translation>y Max.</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="635"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="636"/>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="637"/>
        <source>observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="638"/>
        <source>outliers removed</source>
        <translation>entfernte Ausreißer</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="643"/>
        <source>run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="643"/>
        <source>difference</source>
        <translation>Differenz</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="669"/>
        <source>Check points [m]</source>
        <translation>Kontrollpunkte [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="670"/>
        <source>Reprojection [px]</source>
        <translation>Rückprojektion [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="698"/>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="698"/>
        <source>dE [m]</source>
        <translation>dO [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="698"/>
        <source>dN [m]</source>
        <translation>dN [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="698"/>
        <source>dU [m]</source>
        <translation>dH [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="698"/>
        <source>|dC| [m]</source>
        <translation>|dC| [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="698"/>
        <source>dRotation [°]</source>
        <translation>dRotation [°]</translation>
    </message>
    <message>
        <location filename="../app/gui/adjustment_tab.cc" line="715"/>
        <source>&lt;b&gt;Pose differences&lt;/b&gt; (run %1 − run %2), %3 common images: RMS |dC| %4 m, max %5 m, RMS rotation %6°</source>
        <translation>&lt;b&gt;Posendifferenzen&lt;/b&gt; (Lauf %1 − Lauf %2), %3 gemeinsame Bilder: RMS |dC| %4 m, max. %5 m, RMS Rotation %6°</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::Document</name>
    <message>
        <location filename="../app/gui/document.cc" line="88"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location filename="../app/gui/document.cc" line="134"/>
        <source>Recover autosave</source>
        <translation>Automatische Sicherung wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/gui/document.cc" line="396"/>
        <source>Place %1 in %2</source>
        <translation>%1 in %2 setzen</translation>
    </message>
    <message>
        <location filename="../app/gui/document.cc" line="410"/>
        <source>Delete observation of %1 in %2</source>
        <translation>Messung von %1 in %2 löschen</translation>
    </message>
    <message>
        <location filename="../app/gui/document.cc" line="416"/>
        <source>Add point %1</source>
        <translation>Punkt %1 hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/gui/document.cc" line="423"/>
        <source>Edit point %1</source>
        <translation>Punkt %1 bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/gui/document.cc" line="430"/>
        <source>Delete point %1</source>
        <translation>Punkt %1 löschen</translation>
    </message>
    <message>
        <source>Accept the measurement of %1 in %2</source>
        <translation>Messung von %1 in %2 übernehmen</translation>
    </message>
    <message>
        <source>Accept %1 measurements of %2</source>
        <translation>%1 Messungen von %2 übernehmen</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ImageTab</name>
    <message>
        <location filename="../app/gui/image_tab.cc" line="36"/>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="36"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="36"/>
        <source>From centre [px]</source>
        <translation>Abstand zur Mitte [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="48"/>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="49"/>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="50"/>
        <source>Loupe</source>
        <translation>Lupe</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="53"/>
        <source>Magnifier next to the cursor (L)</source>
        <translation>Vergrößerung neben dem Mauszeiger (L)</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="56"/>
        <source>Brightness</source>
        <translation>Helligkeit</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="61"/>
        <source>Contrast</source>
        <translation>Kontrast</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="66"/>
        <source>Reset display</source>
        <translation>Anzeige zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="84"/>
        <source>Next image</source>
        <translation>Nächstes Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="86"/>
        <source>Previous image</source>
        <translation>Vorheriges Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="88"/>
        <source>Jump to suggestion</source>
        <translation>Zum Vorschlag springen</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="90"/>
        <source>Delete observation</source>
        <translation>Messung löschen</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="134"/>
        <source>x %1  y %2 px   zoom %3</source>
        <translation>x %1  y %2 px   Zoom %3</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="177"/>
        <source>No control point selected: all images.</source>
        <translation>Kein Passpunkt gewählt: alle Bilder.</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="184"/>
        <source>no position (check CRS and poses)</source>
        <translation>keine Position (KBS und Orientierungen prüfen)</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="187"/>
        <source>from surveyed coordinates</source>
        <translation>aus den vermessenen Koordinaten</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="190"/>
        <source>from 1 observation at the surveyed height</source>
        <translation>aus 1 Messung in der vermessenen Höhe</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="193"/>
        <source>triangulated, max. residual %1 px</source>
        <translation>trianguliert, max. Residuum %1 px</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="196"/>
        <source>Point %1: suggestions %2</source>
        <translation>Punkt %1: Vorschläge %2</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="199"/>
        <source>placed</source>
        <translation>gesetzt</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="199"/>
        <source>suggested</source>
        <translation>vorgeschlagen</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="257"/>
        <source>Opening %1 ...</source>
        <translation>%1 wird geöffnet ...</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="282"/>
        <source>Cannot open image %1: %2</source>
        <translation>Bild %1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc"/>
        <source>some of its pixel data cannot be read (GDAL&apos;s messages are in the log)</source>
        <translation>ein Teil seiner Pixeldaten kann nicht gelesen werden (die Meldungen von GDAL stehen im Protokoll)</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc"/>
        <source>Cannot read %1</source>
        <translation>%1 kann nicht gelesen werden</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="311"/>
        <source>Image %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <location filename="../app/gui/image_tab.cc" line="358"/>
        <source>Placed %1 in %2 at %3, %4</source>
        <translation>%1 in %2 bei %3, %4 gesetzt</translation>
    </message>
    <message>
        <source>Sigma [px]</source>
        <translation>Sigma [px]</translation>
    </message>
    <message>
        <source>Correlation</source>
        <translation>Korrelation</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1, accepted</source>
        <translation>%1, übernommen</translation>
    </message>
    <message>
        <source>%1, rejected</source>
        <translation>%1, verworfen</translation>
    </message>
    <message>
        <source>measured (%1)</source>
        <translation>gemessen (%1)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::MainWindow</name>
    <message>
        <location filename="../app/gui/import_actions.cc" line="42"/>
        <source>CRS of the file (EPSG code, PROJ string, or wgs84 / egm96 / utm):</source>
        <translation>KBS der Datei (EPSG-Code, PROJ-Zeichenkette oder wgs84 / egm96 / utm):</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="50"/>
        <source>Folder with the images</source>
        <translation>Ordner mit den Bildern</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="58"/>
        <source>Image list with poses (cancel: GPS from EXIF)</source>
        <translation>Bildliste mit Orientierungen (Abbrechen: GPS aus EXIF)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="59"/>
        <location filename="../app/gui/import_actions.cc" line="117"/>
        <location filename="../app/gui/import_actions.cc" line="149"/>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>CSV-Dateien (*.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="61"/>
        <location filename="../app/gui/import_actions.cc" line="119"/>
        <source>Poses CRS</source>
        <translation>KBS der Orientierungen</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="68"/>
        <source>Attitude</source>
        <translation>Lage</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="69"/>
        <source>Attitude columns: auto, rpy (INS roll/pitch/heading), opk (omega/phi/kappa)</source>
        <translation>Lagespalten: auto, rpy (INS Roll/Nick/Kurs), opk (Omega/Phi/Kappa)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="73"/>
        <location filename="../app/gui/import_actions.cc" line="83"/>
        <location filename="../app/gui/import_actions.cc" line="108"/>
        <source>Import images</source>
        <translation>Bilder importieren</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="78"/>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="79"/>
        <source>Focal length in pixels (0: from EXIF):</source>
        <translation>Brennweite in Pixeln (0: aus EXIF):</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="116"/>
        <source>Image list with poses</source>
        <translation>Bildliste mit Orientierungen</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="121"/>
        <location filename="../app/gui/import_actions.cc" line="128"/>
        <source>Import poses</source>
        <translation>Orientierungen importieren</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="135"/>
        <location filename="../app/gui/import_actions.cc" line="138"/>
        <source>GPS from EXIF</source>
        <translation>GPS aus EXIF</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="146"/>
        <source>OpenDroneMap gcp_list.txt</source>
        <translation>OpenDroneMap gcp_list.txt</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="146"/>
        <source>Control points CSV</source>
        <translation>Passpunkte (CSV)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="148"/>
        <source>GCP lists (*.txt);;All files (*)</source>
        <translation>Passpunktlisten (*.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="154"/>
        <source>Control point CRS</source>
        <translation>KBS der Passpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="158"/>
        <location filename="../app/gui/import_actions.cc" line="163"/>
        <source>Import control points</source>
        <translation>Passpunkte importieren</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="171"/>
        <source>DEM raster</source>
        <translation>DGM-Raster</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="172"/>
        <source>Rasters (*.tif *.tiff *.hgt *.dem *.dt1 *.dt2 *.asc *.img);;All files (*)</source>
        <translation>Raster (*.tif *.tiff *.hgt *.dem *.dt1 *.dt2 *.asc *.img);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="174"/>
        <source>EGM96 (orthometric, e.g. SRTM, Copernicus)</source>
        <translation>EGM96 (orthometrisch, z. B. SRTM, Copernicus)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="175"/>
        <source>ellipsoidal (WGS84)</source>
        <translation>ellipsoidisch (WGS84)</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="177"/>
        <source>DEM heights</source>
        <translation>DGM-Höhen</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="177"/>
        <source>Heights in this DEM are:</source>
        <translation>Die Höhen dieses DGM sind:</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="181"/>
        <location filename="../app/gui/import_actions.cc" line="188"/>
        <source>Set DEM</source>
        <translation>DGM festlegen</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="201"/>
        <source>&amp;Images and poses CSV...</source>
        <translation>&amp;Bilder und Orientierungen (CSV)...</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="202"/>
        <source>&amp;Poses CSV for existing images...</source>
        <translation>&amp;Orientierungen (CSV) für vorhandene Bilder...</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="203"/>
        <source>GPS from &amp;EXIF</source>
        <translation>GPS aus &amp;EXIF</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="205"/>
        <source>&amp;Control points CSV...</source>
        <translation>&amp;Passpunkte (CSV)...</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="207"/>
        <source>OpenDroneMap &amp;gcp_list.txt...</source>
        <translation>OpenDroneMap &amp;gcp_list.txt...</translation>
    </message>
    <message>
        <location filename="../app/gui/import_actions.cc" line="210"/>
        <source>&amp;DEM...</source>
        <translation>&amp;DGM...</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="50"/>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="51"/>
        <source>Scene 3D</source>
        <translation>Szene 3D</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="52"/>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="56"/>
        <source>View graph</source>
        <translation>Ansichtsgraph</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="58"/>
        <source>Adjustment</source>
        <translation>Ausgleichung</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="74"/>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="76"/>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="78"/>
        <source>Problems</source>
        <translation>Probleme</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="79"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/main_window.cc" line="92"/>
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n Fehler</numerusform>
            <numerusform>%n Fehler</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/main_window.cc" line="93"/>
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n Warnung</numerusform>
            <numerusform>%n Warnungen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="138"/>
        <source>Autosaved to %1</source>
        <translation>Automatisch gesichert in %1</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="154"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="155"/>
        <source>&amp;New project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="161"/>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="164"/>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="164"/>
        <source>Aerotri projects (*.json);;All files (*)</source>
        <translation>Aerotri-Projekte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="168"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="171"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="174"/>
        <location filename="../app/gui/main_window.cc" line="399"/>
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="175"/>
        <location filename="../app/gui/main_window.cc" line="184"/>
        <location filename="../app/gui/main_window.cc" line="400"/>
        <source>Aerotri projects (*.json)</source>
        <translation>Aerotri-Projekte (*.json)</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="182"/>
        <source>Save &amp;as...</source>
        <translation>Speichern &amp;unter...</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="183"/>
        <source>Save project as</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="189"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="192"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="193"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="195"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="200"/>
        <source>Check image &amp;files</source>
        <translation>Bild&amp;dateien prüfen</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="202"/>
        <source>&amp;Import</source>
        <translation>&amp;Import</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="205"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="206"/>
        <source>&amp;Image</source>
        <translation>&amp;Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="207"/>
        <source>&amp;Scene 3D</source>
        <translation>&amp;Szene 3D</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="208"/>
        <source>&amp;Control points</source>
        <translation>&amp;Passpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="209"/>
        <source>View &amp;graph</source>
        <translation>Ansichts&amp;graph</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="211"/>
        <source>&amp;Adjustment</source>
        <translation>&amp;Ausgleichung</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="220"/>
        <source>&amp;Placement</source>
        <translation>P&amp;unktmessung</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="225"/>
        <source>%1[*] - Aerotri</source>
        <translation>%1[*] - Aerotri</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="239"/>
        <source>Recover unsaved changes?</source>
        <translation>Ungespeicherte Änderungen wiederherstellen?</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="240"/>
        <source>An autosave of %1 is newer than the project file. Aerotri may have been closed without saving.

Recover the autosaved changes?</source>
        <translation>Eine automatische Sicherung von %1 ist neuer als die Projektdatei. Aerotri wurde möglicherweise ohne Speichern beendet.

Die automatisch gesicherten Änderungen wiederherstellen?</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="246"/>
        <source>Recovered autosaved changes from %1</source>
        <translation>Automatisch gesicherte Änderungen aus %1 wiederhergestellt</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="252"/>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="277"/>
        <source>Cannot save project</source>
        <translation>Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="282"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="323"/>
        <source>%1, %2, %3 scene, %4 px RMS, CP %5 / %6 m</source>
        <translation>%1, %2, Szene %3, %4 px RMS, KP %5 / %6 m</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="392"/>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="393"/>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="57"/>
        <location filename="../app/gui/export_actions.cc" line="119"/>
        <source>mean</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="57"/>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="57"/>
        <location filename="../app/gui/export_actions.cc" line="120"/>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="58"/>
        <location filename="../app/gui/export_actions.cc" line="120"/>
        <source>max</source>
        <translation>Max.</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="58"/>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="60"/>
        <source>X [m]</source>
        <translation>X [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="60"/>
        <source>Y [m]</source>
        <translation>Y [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="61"/>
        <source>Z [m]</source>
        <translation>Z [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="61"/>
        <source>norm [m]</source>
        <translation>Betrag [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="71"/>
        <source>Count:</source>
        <translation>Anzahl:</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="86"/>
        <location filename="../app/gui/export_actions.cc" line="87"/>
        <location filename="../app/gui/export_actions.cc" line="202"/>
        <source>Aerotri run report</source>
        <translation>Aerotri-Laufbericht</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="89"/>
        <source>Run %1, %2; project %3; %4 images; matcher %5; scene %6.</source>
        <translation>Lauf %1, %2; Projekt %3; %4 Bilder; Zuordnung %5; Szene %6.</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="96"/>
        <source>Test-only correspondences synthesized from the ground truth.</source>
        <translation>Nur für Tests: Korrespondenzen aus der Referenz (Ground Truth) erzeugt.</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="97"/>
        <source>Summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="99"/>
        <source>correspondences (all)</source>
        <translation>Korrespondenzen (alle)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="100"/>
        <source>correspondences (verified)</source>
        <translation>Korrespondenzen (verifiziert)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="101"/>
        <source>view pairs</source>
        <translation>Bildpaare</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="102"/>
        <source>prediction error before / px (median)</source>
        <translation>Vorhersagefehler vorher / px (Median)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="104"/>
        <source>prediction error after / px (median)</source>
        <translation>Vorhersagefehler nachher / px (Median)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="106"/>
        <source>mean observations per point</source>
        <translation>mittlere Messungen je Punkt</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="107"/>
        <source>iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="108"/>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="109"/>
        <location filename="../app/gui/export_actions.cc" line="137"/>
        <source>observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="110"/>
        <source>outliers removed</source>
        <translation>entfernte Ausreißer</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="111"/>
        <source>GPS bias [m]</source>
        <translation>GPS-Versatz [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="112"/>
        <source>lever arm [m]</source>
        <translation>Hebelarm [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="113"/>
        <source>boresight [°]</source>
        <translation>Boresight [°]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="114"/>
        <source>total time [s]</source>
        <translation>Gesamtzeit [s]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="119"/>
        <source>Reprojection residuals [px]</source>
        <translation>Rückprojektionsresiduen [px]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="128"/>
        <source>Check points</source>
        <translation>Kontrollpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="130"/>
        <source>GCPs</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="136"/>
        <source>Control point errors [m]</source>
        <translation>Fehler der Pass- und Kontrollpunkte [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="136"/>
        <source>id</source>
        <translation>ID</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="137"/>
        <source>kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="142"/>
        <source>GCP</source>
        <translation>GCP</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="143"/>
        <source>CP</source>
        <translation>CP</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="153"/>
        <source>Ground truth</source>
        <translation>Referenz (Ground Truth)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="153"/>
        <source>camera position RMSE [m]</source>
        <translation>RMSE Kameraposition [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="155"/>
        <source>camera rotation RMSE [°]</source>
        <translation>RMSE Kamerarotation [°]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="157"/>
        <source>point RMSE [m]</source>
        <translation>RMSE Punkte [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="159"/>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="238"/>
        <source>Report as &amp;HTML...</source>
        <translation>Bericht als &amp;HTML...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="239"/>
        <source>HTML (*.html)</source>
        <translation>HTML (*.html)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="240"/>
        <source>Report as &amp;PDF...</source>
        <translation>Bericht als &amp;PDF...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="241"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="242"/>
        <source>Report as &amp;JSON...</source>
        <translation>Bericht als &amp;JSON...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="243"/>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="244"/>
        <source>Adjusted poses CSV (&amp;omega, phi, kappa)...</source>
        <translation>Ausgeglichene Posen als CSV (&amp;Omega, Phi, Kappa)...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="245"/>
        <location filename="../app/gui/export_actions.cc" line="247"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="246"/>
        <source>Adjusted poses CSV (&amp;roll, pitch, heading)...</source>
        <translation>Ausgeglichene Posen als CSV (&amp;Roll, Pitch, Heading)...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="248"/>
        <source>Sparse cloud as P&amp;LY...</source>
        <translation>Dünne Punktwolke als P&amp;LY...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="249"/>
        <source>PLY (*.ply)</source>
        <translation>PLY (*.ply)</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="250"/>
        <source>&amp;COLMAP text model...</source>
        <translation>&amp;COLMAP-Textmodell...</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="256"/>
        <location filename="../app/gui/export_actions.cc" line="263"/>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="257"/>
        <source>No run to export: run the pipeline first.</source>
        <translation>Kein Lauf zum Exportieren: bitte zuerst die Verarbeitung starten.</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="262"/>
        <source>COLMAP model folder</source>
        <translation>Ordner für das COLMAP-Modell</translation>
    </message>
    <message>
        <location filename="../app/gui/export_actions.cc" line="268"/>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="57"/>
        <source>Pair</source>
        <translation>Paar</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="81"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="203"/>
        <source>E&amp;xport</source>
        <translation>E&amp;xport</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="210"/>
        <source>&amp;Pair inspector</source>
        <translation>&amp;Paaransicht</translation>
    </message>
    <message>
        <location filename="../app/gui/main_window.cc" line="340"/>
        <source>Reviewing run %1</source>
        <translation>Lauf %1 wird geprüft</translation>
    </message>
    <message>
        <source>Loading run %1...</source>
        <translation>Lauf %1 wird geladen...</translation>
    </message>
    <message>
        <source>Loading runs %1 and %2...</source>
        <translation>Läufe %1 und %2 werden geladen...</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::MeasurePanel</name>
    <message>
        <source>Measure in all images</source>
        <translation>In allen Bildern messen</translation>
    </message>
    <message>
        <source>Measure the selected point in every image where it is predicted: target detection and least-squares matching from its manual observations (Ctrl+M)</source>
        <translation>Den gewählten Punkt in jedem Bild messen, in dem er vorhergesagt ist: Zielmarkenerkennung und Kleinste-Quadrate-Zuordnung aus seinen manuellen Messungen (Strg+M)</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <source>Accept the measurement in the current image (A)</source>
        <translation>Die Messung im aktuellen Bild übernehmen (A)</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Verwerfen</translation>
    </message>
    <message>
        <source>Reject the measurement in the current image (R)</source>
        <translation>Die Messung im aktuellen Bild verwerfen (R)</translation>
    </message>
    <message>
        <source>Accept all</source>
        <translation>Alle übernehmen</translation>
    </message>
    <message>
        <source>Accept every measurement not rejected, as one undo step (Ctrl+Shift+A)</source>
        <translation>Jede nicht verworfene Messung übernehmen, als ein Rückgängig-Schritt (Strg+Umschalt+A)</translation>
    </message>
    <message>
        <source>Reject all</source>
        <translation>Alle verwerfen</translation>
    </message>
    <message>
        <source>Reject every measurement not accepted yet</source>
        <translation>Jede noch nicht übernommene Messung verwerfen</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Targets, then matching</source>
        <translation>Zielmarken, dann Zuordnung</translation>
    </message>
    <message>
        <source>Targets only</source>
        <translation>Nur Zielmarken</translation>
    </message>
    <message>
        <source>Matching only</source>
        <translation>Nur Zuordnung</translation>
    </message>
    <message>
        <source>Square</source>
        <translation>Quadrat</translation>
    </message>
    <message>
        <source>Circle or ring</source>
        <translation>Kreis oder Ring</translation>
    </message>
    <message>
        <source>Cross</source>
        <translation>Kreuz</translation>
    </message>
    <message>
        <source>Checkerboard corner</source>
        <translation>Schachbrettecke</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Side or diameter of the signal on the ground</source>
        <translation>Seitenlänge oder Durchmesser der Signalisierung am Boden</translation>
    </message>
    <message>
        <source>area</source>
        <translation>Fläche</translation>
    </message>
    <message>
        <source>The images sample each pixel at N x N points (a renderer&apos;s supersampling) rather than integrating over it; used by the square model with a known size</source>
        <translation>Die Bilder tasten jedes Pixel an N x N Punkten ab (Supersampling eines Renderers), statt über das Pixel zu integrieren; genutzt vom Quadratmodell bei bekannter Größe</translation>
    </message>
    <message>
        <source>The reference patch around the best manual observation</source>
        <translation>Der Referenzausschnitt um die beste manuelle Messung</translation>
    </message>
    <message>
        <source>Measurement</source>
        <translation>Messung</translation>
    </message>
    <message>
        <source>Mode</source>
        <translation>Modus</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Zielmarke</translation>
    </message>
    <message>
        <source>Target size</source>
        <translation>Zielmarkengröße</translation>
    </message>
    <message>
        <source>Pixel samples</source>
        <translation>Abtastpunkte je Pixel</translation>
    </message>
    <message>
        <source>Select a control point to measure.</source>
        <translation>Einen Passpunkt zum Messen wählen.</translation>
    </message>
    <message>
        <source>Measuring %1 failed: %2</source>
        <translation>Messen von %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Measuring %1 in every image ...</source>
        <translation>%1 wird in jedem Bild gemessen ...</translation>
    </message>
    <message>
        <source>Measuring cancelled.</source>
        <translation>Messen abgebrochen.</translation>
    </message>
    <message>
        <source>No manual observation: matching starts from the best detected target.</source>
        <translation>Keine manuelle Messung: die Zuordnung beginnt bei der besten erkannten Zielmarke.</translation>
    </message>
    <message>
        <source>Reference: %1 (manual, sigma %2 px)</source>
        <translation>Referenz: %1 (manuell, Sigma %2 px)</translation>
    </message>
    <message>
        <source>%1: measured in %2 of %3 images (%4 s)</source>
        <translation>%1: in %2 von %3 Bildern gemessen (%4 s)</translation>
    </message>
    <message>
        <source>Nothing to accept in %1.</source>
        <translation>In %1 gibt es nichts zu übernehmen.</translation>
    </message>
    <message>
        <source>Accepted %1 measurements of %2.</source>
        <translation>%1 Messungen von %2 übernommen.</translation>
    </message>
    <message>
        <source>%1: %2 of %3 images measured; %4 accepted, %5 rejected, %6 open</source>
        <translation>%1: %2 von %3 Bildern gemessen; %4 übernommen, %5 verworfen, %6 offen</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <source>outside the image</source>
        <translation>außerhalb des Bildes</translation>
    </message>
    <message>
        <source>at the image border</source>
        <translation>am Bildrand</translation>
    </message>
    <message>
        <source>no texture</source>
        <translation>keine Textur</translation>
    </message>
    <message>
        <source>saturated</source>
        <translation>gesättigt</translation>
    </message>
    <message>
        <source>no target found</source>
        <translation>keine Zielmarke gefunden</translation>
    </message>
    <message>
        <source>low correlation</source>
        <translation>geringe Korrelation</translation>
    </message>
    <message>
        <source>sigma too large</source>
        <translation>Sigma zu groß</translation>
    </message>
    <message>
        <source>too many iterations</source>
        <translation>zu viele Iterationen</translation>
    </message>
    <message>
        <source>matching failed</source>
        <translation>Zuordnung fehlgeschlagen</translation>
    </message>
    <message>
        <source>too far from the prediction</source>
        <translation>zu weit von der Vorhersage</translation>
    </message>
    <message>
        <source>no reference observation</source>
        <translation>keine Referenzmessung</translation>
    </message>
    <message>
        <source>image not readable</source>
        <translation>Bild nicht lesbar</translation>
    </message>
    <message>
        <source>target</source>
        <translation>Zielmarke</translation>
    </message>
    <message>
        <source>matching</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <source>%1 is predicted in no image without a manual observation: it has no position, or it falls outside every other image.</source>
        <translation>%1 ist in keinem Bild ohne manuelle Messung vorhergesagt: der Punkt hat keine Position oder liegt außerhalb aller anderen Bilder.</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PairTab</name>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="114"/>
        <source>No pair: click a cell of the adjacency matrix (View graph).</source>
        <translation>Kein Paar: Klicken Sie auf eine Zelle der Adjazenzmatrix (Bildgraph).</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc"/>
        <source>Cannot read %1</source>
        <translation>%1 kann nicht gelesen werden</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="116"/>
        <source>Matcher whose stored matches are shown</source>
        <translation>Zuordnungsverfahren, dessen gespeicherte Zuordnungen gezeigt werden</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="117"/>
        <source>Show rejected</source>
        <translation>Verworfene zeigen</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="119"/>
        <source>Descriptor matches (FLANN, ratio test) that failed verification or were not found by the guided matcher</source>
        <translation>Deskriptor-Zuordnungen (FLANN, Ratio-Test), die die Verifikation nicht bestanden oder vom geführten Verfahren nicht gefunden wurden</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="121"/>
        <source>Prediction errors</source>
        <translation>Vorhersagefehler</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="123"/>
        <source>Vector from the position predicted by the measured poses and the ground plane to the matched position</source>
        <translation>Vektor von der aus gemessenen Posen und Geländeebene vorhergesagten zur zugeordneten Position</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="126"/>
        <source>Matches of</source>
        <translation>Zuordnungen von</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="141"/>
        <source>Circles: verified matches (same colour in both images); red crosses: rejected; hover a feature for its partner, the epipolar line (cyan) and the prediction window (magenta); yellow: prediction error vectors.</source>
        <translation>Kreise: verifizierte Zuordnungen (gleiche Farbe in beiden Bildern); rote Kreuze: verworfen; Maus über ein Merkmal zeigt den Partner, die Epipolarlinie (cyan) und das Vorhersagefenster (magenta); gelb: Vorhersagefehler-Vektoren.</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="360"/>
        <source>Loading the pair and matching its rejected candidates...</source>
        <translation>Paar wird geladen, verworfene Kandidaten werden zugeordnet...</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="361"/>
        <source>Loading the pair...</source>
        <translation>Paar wird geladen...</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="473"/>
        <source>%1 features / %2 features; %3 verified matches (%4)</source>
        <translation>%1 Merkmale / %2 Merkmale; %3 verifizierte Zuordnungen (%4)</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="477"/>
        <source>none stored for %1</source>
        <translation>keine gespeichert für %1</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="478"/>
        <source>; %1 rejected</source>
        <translation>; %1 verworfen</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="479"/>
        <source>; F from verification</source>
        <translation>; F aus der Verifikation</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="479"/>
        <source>; F from the measured poses</source>
        <translation>; F aus den gemessenen Posen</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="480"/>
        <source>; no epipolar geometry</source>
        <translation>; keine Epipolargeometrie</translation>
    </message>
    <message>
        <location filename="../app/gui/pair_tab.cc" line="482"/>
        <source>; median prediction error %1 px (measured poses, ground plane)</source>
        <translation>; Median des Vorhersagefehlers %1 px (gemessene Posen, Geländeebene)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PointsModel</name>
    <message>
        <location filename="../app/gui/points_tab.cc" line="44"/>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="46"/>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="48"/>
        <source>X / East / Lon</source>
        <translation>X / Rechtswert / Länge</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="50"/>
        <source>Y / North / Lat</source>
        <translation>Y / Hochwert / Breite</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="52"/>
        <source>Z / Height</source>
        <translation>Z / Höhe</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="54"/>
        <source>σX [m]</source>
        <translation>σX [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="56"/>
        <source>σY [m]</source>
        <translation>σY [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="58"/>
        <source>σZ [m]</source>
        <translation>σZ [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="60"/>
        <source>Observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="62"/>
        <source>Check</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="78"/>
        <source>empty id</source>
        <translation>leere ID</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="81"/>
        <source>duplicate id</source>
        <translation>doppelte ID</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="84"/>
        <source>coordinates not finite</source>
        <translation>Koordinaten nicht endlich</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="85"/>
        <source>sigma must be positive</source>
        <translation>Sigma muss positiv sein</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/points_tab.cc" line="87"/>
        <source>%n observation(s), needs 2</source>
        <translation>
            <numerusform>%n Messung, mindestens 2 nötig</numerusform>
            <numerusform>%n Messungen, mindestens 2 nötig</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="92"/>
        <source>triangulated %1 m from surveyed (measured poses)</source>
        <translation>trianguliert %1 m von der Vermessung entfernt (gemessene Orientierungen)</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="153"/>
        <source>A point id cannot be empty.</source>
        <translation>Eine Punkt-ID darf nicht leer sein.</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="157"/>
        <source>Point id &apos;%1&apos; is already used.</source>
        <translation>Die Punkt-ID &apos;%1&apos; ist schon vergeben.</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="169"/>
        <source>Type must be &apos;gcp&apos; or &apos;cp&apos;, not &apos;%1&apos;.</source>
        <translation>Der Typ muss &apos;gcp&apos; oder &apos;cp&apos; sein, nicht &apos;%1&apos;.</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="177"/>
        <source>&apos;%1&apos; is not a finite number.</source>
        <translation>&apos;%1&apos; ist keine endliche Zahl.</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="182"/>
        <source>A sigma must be positive (got %1).</source>
        <translation>Ein Sigma muss positiv sein (erhalten: %1).</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PointsTab</name>
    <message>
        <location filename="../app/gui/points_tab.cc" line="207"/>
        <source>Add GCP</source>
        <translation>Passpunkt hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="208"/>
        <source>Add check point</source>
        <translation>Kontrollpunkt hinzufügen</translation>
    </message>
    <message>
        <location filename="../app/gui/points_tab.cc" line="209"/>
        <source>Delete point</source>
        <translation>Punkt löschen</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ProblemsList</name>
    <message>
        <location filename="../app/gui/docks.cc" line="126"/>
        <source>Severity</source>
        <translation>Schwere</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc"/>
        <source>the workspace database cannot be read, so its runs are not shown: %1</source>
        <translation>die Arbeitsbereichsdatenbank kann nicht gelesen werden, ihre Läufe werden daher nicht gezeigt: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="126"/>
        <source>Item</source>
        <translation>Element</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="126"/>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="182"/>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="182"/>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ProjectTree</name>
    <message>
        <location filename="../app/gui/docks.cc" line="36"/>
        <source>Item</source>
        <translation>Element</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="36"/>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="74"/>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="77"/>
        <source>%1 x %2 px, f %3 px</source>
        <translation>%1 x %2 px, f %3 px</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="81"/>
        <source>Images</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="84"/>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="84"/>
        <source> + attitude</source>
        <translation> + Lage</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="84"/>
        <source>no GPS</source>
        <translation>kein GPS</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="85"/>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/gui/docks.cc" line="88"/>
        <source>%1, %n observation(s)</source>
        <translation>
            <numerusform>%1, %n Messung</numerusform>
            <numerusform>%1, %n Messungen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="89"/>
        <source>GCP</source>
        <translation>Passpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="89"/>
        <source>check point</source>
        <translation>Kontrollpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="92"/>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="94"/>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="96"/>
        <source>Run %1</source>
        <translation>Lauf %1</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PropertiesView</name>
    <message>
        <source>not set (m)</source>
        <translation>nicht gesetzt (m)</translation>
    </message>
    <message>
        <source>Set ground plane height</source>
        <translation>Höhe der Bodenebene setzen</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="241"/>
        <location filename="../app/gui/docks.cc" line="256"/>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="242"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="242"/>
        <source>%1 x %2 px</source>
        <translation>%1 x %2 px</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="243"/>
        <source>Focal length</source>
        <translation>Brennweite</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="243"/>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="244"/>
        <source>Principal point</source>
        <translation>Bildhauptpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="244"/>
        <source>%1, %2 px</source>
        <translation>%1, %2 px</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="245"/>
        <source>Distortion</source>
        <translation>Verzeichnung</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="254"/>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="255"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="257"/>
        <source>Group</source>
        <translation>Gruppe</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="258"/>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="260"/>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="266"/>
        <source>Roll, pitch, heading</source>
        <translation>Roll, Nick, Kurs</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="266"/>
        <source>Omega, phi, kappa</source>
        <translation>Omega, Phi, Kappa</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="270"/>
        <source>Centre (ENU)</source>
        <translation>Zentrum (ENU)</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="274"/>
        <source>Pose</source>
        <translation>Orientierung</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="274"/>
        <source>none (needs GPS and attitude)</source>
        <translation>keine (braucht GPS und Lage)</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="279"/>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="280"/>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="280"/>
        <source>ground control point</source>
        <translation>Passpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="280"/>
        <source>check point</source>
        <translation>Kontrollpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="281"/>
        <source>Coordinates</source>
        <translation>Koordinaten</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="284"/>
        <source>Sigma</source>
        <translation>Sigma</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="288"/>
        <source>in %1</source>
        <translation>in %1</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="294"/>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="295"/>
        <source>Heights</source>
        <translation>Höhen</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="298"/>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="299"/>
        <source>CRS</source>
        <translation>KBS</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="302"/>
        <source>ENU origin</source>
        <translation>ENU-Ursprung</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="307"/>
        <source>Georeference</source>
        <translation>Georeferenz</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="309"/>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="310"/>
        <source>Images</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="311"/>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="313"/>
        <source>Ground plane height</source>
        <translation>Höhe der Bodenebene</translation>
    </message>
    <message>
        <location filename="../app/gui/docks.cc" line="313"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::RunPanel</name>
    <message numerus="yes">
        <source>Not run: %n error(s) in the project (the Problems dock lists them):</source>
        <translation>
            <numerusform>Nicht gestartet: %n Fehler im Projekt (das Fenster „Probleme“ listet sie auf):</numerusform>
            <numerusform>Nicht gestartet: %n Fehler im Projekt (das Fenster „Probleme“ listet sie auf):</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="53"/>
        <source>Features</source>
        <translation>Merkmale</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="54"/>
        <source>View selection</source>
        <translation>Bildauswahl</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="55"/>
        <source>Matching</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="56"/>
        <source>Triangulation</source>
        <translation>Triangulation</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="57"/>
        <location filename="../app/gui/run_panel.cc" line="233"/>
        <location filename="../app/gui/run_panel.cc" line="256"/>
        <location filename="../app/gui/run_panel.cc" line="419"/>
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="58"/>
        <source>Adjustment</source>
        <translation>Ausgleichung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="218"/>
        <source>What to run</source>
        <translation>Was gerechnet wird</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="221"/>
        <source>Features, view selection and matching</source>
        <translation>Merkmale, Bildauswahl und Zuordnung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="223"/>
        <source>Off: triangulate and adjust the matches already stored in the workspace.</source>
        <translation>Aus: die bereits im Arbeitsbereich gespeicherten Zuordnungen triangulieren und ausgleichen.</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="224"/>
        <source>Triangulation and adjustment</source>
        <translation>Triangulation und Ausgleichung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="226"/>
        <source>Off: only match (nothing is stored as a run).</source>
        <translation>Aus: nur zuordnen (es wird kein Lauf gespeichert).</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="230"/>
        <source>Ground plane</source>
        <translation>Geländeebene</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="231"/>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="237"/>
        <source>FLANN k-d tree (baseline)</source>
        <translation>FLANN k-d-Baum (Referenz)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="238"/>
        <source>FLANN k-means</source>
        <translation>FLANN k-Means</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="239"/>
        <source>FLANN auto-tuned</source>
        <translation>FLANN automatisch abgestimmt</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="240"/>
        <source>Guided: homography</source>
        <translation>Geführt: Homographie</translation>
    </message>
    <message>
        <source>Project&apos;s scene (DEM when there is one)</source>
        <translation>Szene des Projekts (DGM, wenn vorhanden)</translation>
    </message>
    <message>
        <source>Guided for the scene (DEM or reconstructing)</source>
        <translation>Geführt passend zur Szene (DGM oder rekonstruierend)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="241"/>
        <source>Guided: DEM</source>
        <translation>Geführt: DGM</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="242"/>
        <source>Reconstructing</source>
        <translation>Rekonstruierend</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="244"/>
        <location filename="../app/gui/run_panel.cc" line="419"/>
        <source>Matcher</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="248"/>
        <source>Cost terms</source>
        <translation>Kostenterme</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="250"/>
        <source>Term</source>
        <translation>Term</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="251"/>
        <source>Sigma</source>
        <translation>Sigma</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="252"/>
        <source>Robust loss</source>
        <translation>Robuste Verlustfunktion</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="253"/>
        <source>Scale</source>
        <translation>Skala</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="255"/>
        <source>Reprojection</source>
        <translation>Rückprojektion</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="255"/>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="255"/>
        <source>INS attitude</source>
        <translation>INS-Lage</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="255"/>
        <source>Mounting priors</source>
        <translation>Einbau-Vorinformation</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="256"/>
        <source>Camera groups</source>
        <translation>Kameragruppen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="256"/>
        <source>GCP</source>
        <translation>GCP</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="257"/>
        <source>squared</source>
        <translation>quadratisch</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="257"/>
        <source>Huber</source>
        <translation>Huber</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="257"/>
        <source>pseudo-Huber</source>
        <translation>Pseudo-Huber</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="258"/>
        <source>Cauchy</source>
        <translation>Cauchy</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="258"/>
        <source>Blake-Zisserman</source>
        <translation>Blake-Zisserman</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="258"/>
        <source>corrupted Gaussian</source>
        <translation>gestörte Gauß-Verteilung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="267"/>
        <location filename="../app/gui/run_panel.cc" line="365"/>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="270"/>
        <location filename="../app/gui/run_panel.cc" line="278"/>
        <location filename="../app/gui/run_panel.cc" line="281"/>
        <location filename="../app/gui/run_panel.cc" line="318"/>
        <location filename="../app/gui/run_panel.cc" line="331"/>
        <location filename="../app/gui/run_panel.cc" line="341"/>
        <location filename="../app/gui/run_panel.cc" line="346"/>
        <location filename="../app/gui/run_panel.cc" line="367"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="270"/>
        <location filename="../app/gui/run_panel.cc" line="274"/>
        <source>per image</source>
        <translation>je Bild</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="274"/>
        <location filename="../app/gui/run_panel.cc" line="336"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="289"/>
        <source>see free parameters</source>
        <translation>siehe freie Parameter</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="289"/>
        <source>point sigmas</source>
        <translation>Punkt-Sigmas</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="300"/>
        <source>Loss scale in sigmas of the whitened residual</source>
        <translation>Skala der Verlustfunktion in Sigma des normierten Residuums</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="306"/>
        <source>Free parameters</source>
        <translation>Freie Parameter</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="312"/>
        <source>fixed</source>
        <translation>fest</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="313"/>
        <source>one per block</source>
        <translation>einer je Block</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="314"/>
        <source>one per flight</source>
        <translation>einer je Flug</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="316"/>
        <source>GPS bias</source>
        <translation>GPS-Versatz</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="320"/>
        <source>GPS drift</source>
        <translation>GPS-Drift</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="323"/>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="326"/>
        <source>Bias per image group (flight)</source>
        <translation>Versatz je Bildgruppe (Flug)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="386"/>
        <source>per image group (strip)</source>
        <translation>je Bildgruppe (Streifen)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="387"/>
        <source>The drift is estimated per image group: switching it on ticks that too</source>
        <translation>Die Drift wird je Bildgruppe geschätzt: Einschalten setzt auch dieses Häkchen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="312"/>
        <source>FLANN (= k-d tree)</source>
        <translation>FLANN (= k-d-Baum)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="432"/>
        <source>All other settings (keys of docs/settings.md)</source>
        <translation>Alle weiteren Einstellungen (Schlüssel aus docs/settings.md)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="328"/>
        <source>Lever arm</source>
        <translation>Hebelarm</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="333"/>
        <source>Boresight</source>
        <translation>Boresight</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="339"/>
        <source>DEM offset per cell</source>
        <translation>DGM-Versatz je Zelle</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="341"/>
        <source>none</source>
        <translation>keiner</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="343"/>
        <source>Scene term: estimate one vertical DEM offset per cell of this size (SRTM errors are correlated over hundreds of metres)</source>
        <translation>Szenenterm: je Zelle dieser Größe einen vertikalen DGM-Versatz schätzen (SRTM-Fehler sind über Hunderte Meter korreliert)</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="348"/>
        <source>Focal length</source>
        <translation>Brennweite</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="349"/>
        <source>Principal point</source>
        <translation>Bildhauptpunkt</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="351"/>
        <source>Distortion</source>
        <translation>Verzeichnung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="354"/>
        <source>Add GPS bias and boresight when &gt;= 3 GCPs carry them</source>
        <translation>GPS-Versatz und Boresight schätzen, wenn &gt;= 3 Passpunkte sie tragen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="360"/>
        <source>Outlier removal</source>
        <translation>Ausreißerentfernung</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="364"/>
        <source>Rounds</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="365"/>
        <source>Max reprojection error</source>
        <translation>Max. Rückprojektionsfehler</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="367"/>
        <source>Max scene distance</source>
        <translation>Max. Abstand zur Szene</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="367"/>
        <location filename="../app/gui/run_panel.cc" line="568"/>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="371"/>
        <source>Min observations per point</source>
        <translation>Min. Messungen je Punkt</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="383"/>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="384"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="415"/>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="419"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="419"/>
        <source>Created</source>
        <translation>Erstellt</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="419"/>
        <source>Reproj. RMS</source>
        <translation>Rückproj. RMS</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="419"/>
        <source>CP RMSE H/V</source>
        <translation>CP RMSE H/V</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="426"/>
        <source>Review</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="427"/>
        <source>Compare two</source>
        <translation>Zwei vergleichen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="428"/>
        <source>Use its settings</source>
        <translation>Seine Einstellungen übernehmen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="456"/>
        <source>Select exactly two runs to compare.</source>
        <translation>Wählen Sie genau zwei Läufe zum Vergleichen.</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="529"/>
        <source>Save the project first: runs are stored in its workspace.</source>
        <translation>Speichern Sie zuerst das Projekt: Läufe werden in seinem Arbeitsbereich gespeichert.</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="535"/>
        <source>The project has no images.</source>
        <translation>Das Projekt hat keine Bilder.</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="563"/>
        <source>stored</source>
        <translation>gespeichert</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="602"/>
        <source>Running...</source>
        <translation>Läuft...</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="611"/>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="647"/>
        <location filename="../app/gui/run_panel.cc" line="664"/>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="650"/>
        <source>ETA %1</source>
        <translation>Rest %1</translation>
    </message>
    <message>
        <source>Cancelled; %1.</source>
        <translation>Abgebrochen; %1.</translation>
    </message>
    <message>
        <source>the workspace is unchanged</source>
        <translation>der Arbeitsbereich ist unverändert</translation>
    </message>
    <message>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="671"/>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="674"/>
        <source>Run failed: %1</source>
        <translation>Lauf fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/run_panel.cc" line="704"/>
        <source>%1 images, %2 points, %3 observations, %4 outliers removed</source>
        <translation>%1 Bilder, %2 Punkte, %3 Messungen, %4 Ausreißer entfernt</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::SceneTab</name>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="79"/>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc"/>
        <source>the 3D view cannot show the DEM: %1</source>
        <translation>die 3D-Ansicht kann das DGM nicht zeigen: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="80"/>
        <source>Cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="81"/>
        <source>Footprints</source>
        <translation>Bildabdeckungen</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="82"/>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="83"/>
        <source>Labels</source>
        <translation>Beschriftungen</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="84"/>
        <source>Sparse cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="94"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="120"/>
        <source>Left drag: rotate, right drag: pan, wheel: zoom, click a camera: open its image</source>
        <translation>Links ziehen: drehen, rechts ziehen: verschieben, Rad: zoomen, Kamera anklicken: Bild öffnen</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="85"/>
        <source>Error ellipsoids</source>
        <translation>Fehlerellipsoide</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="97"/>
        <source>Adjusted poses</source>
        <translation>Ausgeglichene Orientierungen</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="99"/>
        <source>Cameras at the poses of the adjustment (off: GPS/INS poses)</source>
        <translation>Kameras in den Orientierungen der Ausgleichung (aus: GPS/INS-Orientierungen)</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="102"/>
        <source> Colour cloud by </source>
        <translation> Punktwolke einfärben nach </translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="104"/>
        <source>height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="105"/>
        <source>reprojection error</source>
        <translation>Rückprojektionsfehler</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="107"/>
        <source>track length</source>
        <translation>Spurlänge</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="111"/>
        <source> Ellipsoid scale </source>
        <translation> Ellipsoid-Maßstab </translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="113"/>
        <source>auto</source>
        <translation>automatisch</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="115"/>
        <source>× %1</source>
        <translation>× %1</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="116"/>
        <source>Magnification of the 1-sigma error ellipsoids</source>
        <translation>Vergrößerung der 1-Sigma-Fehlerellipsoide</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="141"/>
        <source>Height (m)</source>
        <translation>Höhe (m)</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="144"/>
        <source>Reprojection error (px)</source>
        <translation>Rückprojektionsfehler (px)</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="147"/>
        <source>Track length (images)</source>
        <translation>Spurlänge (Bilder)</translation>
    </message>
    <message>
        <location filename="../app/gui/scene_tab.cc" line="368"/>
        <source>1-sigma error ellipsoids, magnified %1x (blue: camera centres, orange: control points)</source>
        <translation>1-Sigma-Fehlerellipsoide, %1-fach vergrößert (blau: Projektionszentren, orange: Pass- und Kontrollpunkte)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ViewGraphTab</name>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="234"/>
        <source>Ground plane</source>
        <translation>Geländeebene</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="235"/>
        <location filename="../app/gui/view_graph_tab.cc" line="365"/>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="240"/>
        <location filename="../app/gui/view_graph_tab.cc" line="336"/>
        <source>Run view selection</source>
        <translation>Bildauswahl rechnen</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="241"/>
        <source>Select the view pairs for this scene (stored in the workspace)</source>
        <translation>Bildpaare für diese Szene auswählen (im Arbeitsbereich gespeichert)</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="243"/>
        <source>Scene:</source>
        <translation>Szene:</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="259"/>
        <source>Cells: O_ij from white (0) to blue (1); orange frame: selected only under the other scene; red frame: only under this one. Hover for O_ij and α_ij, click to inspect.</source>
        <translation>Zellen: O_ij von weiß (0) bis blau (1); orangefarbener Rahmen: nur in der anderen Szene ausgewählt; roter Rahmen: nur in dieser. Maus darüber zeigt O_ij und α_ij, Klick öffnet das Paar.</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="284"/>
        <source>Green dot / green line: pair added for connectivity (below the thresholds, so that every image keeps its best partners and the block stays connected).</source>
        <translation>Grüner Punkt / grüne Linie: für den Zusammenhang hinzugefügtes Paar (unter den Schwellen, damit jedes Bild seine besten Partner behält und der Block zusammenhängt).</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="336"/>
        <source>Recompute</source>
        <translation>Neu rechnen</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="338"/>
        <source>Geometry graph (plan view)</source>
        <translation>Geometriegraph (Grundriss)</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="339"/>
        <source>East [m]</source>
        <translation>Ost [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="340"/>
        <source>North [m]</source>
        <translation>Nord [m]</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="344"/>
        <source>The project has no DEM.</source>
        <translation>Das Projekt hat kein DGM.</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="345"/>
        <source>No view selection for this scene yet.</source>
        <translation>Für diese Szene gibt es noch keine Bildauswahl.</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="357"/>
        <source>%1 images, %2 pairs selected of %3 candidates (O_ij &gt; %4, α_ij ≤ %5°)</source>
        <translation>%1 Bilder, %2 Paare aus %3 Kandidaten ausgewählt (O_ij &gt; %4, α_ij ≤ %5°)</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="389"/>
        <source>; %1 added for connectivity</source>
        <translation>; %1 für den Zusammenhang hinzugefügt</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="364"/>
        <source>; vs. %1: %2 only here, %3 only there</source>
        <translation>; gegenüber %1: %2 nur hier, %3 nur dort</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="365"/>
        <source>plane</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="378"/>
        <source>pair (opacity = O_ij)</source>
        <translation>Paar (Deckkraft = O_ij)</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="408"/>
        <source>pair added for connectivity</source>
        <translation>für den Zusammenhang hinzugefügtes Paar</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="389"/>
        <source>camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="413"/>
        <source>View selection failed: %1</source>
        <translation>Bildauswahl fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../app/gui/view_graph_tab.cc" line="421"/>
        <source>Selecting views...</source>
        <translation>Bilder werden ausgewählt...</translation>
    </message>
</context>
<context>
    <name>aerotri::widgets::ImageView</name>
    <message>
        <location filename="../widgets/image_view.cc" line="484"/>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
    <message>
        <location filename="../widgets/image_view.cc"/>
        <source>unreadable tile</source>
        <translation>unlesbare Kachel</translation>
    </message>
</context>
<context>
    <name>aerotri::widgets::PlotView</name>
    <message>
        <location filename="../widgets/plot_view.cc" line="364"/>
        <source>Right-click to save the plot as PNG or SVG</source>
        <translation>Rechtsklick speichert das Diagramm als PNG oder SVG</translation>
    </message>
    <message>
        <location filename="../widgets/plot_view.cc" line="398"/>
        <source>Save plot as PNG or SVG...</source>
        <translation>Diagramm als PNG oder SVG speichern...</translation>
    </message>
    <message>
        <location filename="../widgets/plot_view.cc" line="403"/>
        <source>Save plot</source>
        <translation>Diagramm speichern</translation>
    </message>
    <message>
        <location filename="../widgets/plot_view.cc" line="404"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../app/gui/main.cc" line="29"/>
        <source>Aerial triangulation workstation</source>
        <translation>Arbeitsplatz für Aerotriangulation</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="33"/>
        <location filename="../app/gui/main.cc" line="62"/>
        <source>Project file to open.</source>
        <translation>Zu öffnende Projektdatei.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="37"/>
        <source>View to show: image, scene, points, adjacency, pair, adjustment.</source>
        <translation>Anzuzeigende Ansicht: image, scene, points, adjacency, pair, adjustment.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="42"/>
        <source>Render the view into this PNG and exit.</source>
        <translation>Die Ansicht in diese PNG-Datei rendern und beenden.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="45"/>
        <source>Image to show in the image view.</source>
        <translation>Im Bildfenster anzuzeigendes Bild.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="49"/>
        <source>Control point to select and centre on.</source>
        <translation>Auszuwählender und zu zentrierender Passpunkt.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="53"/>
        <source>User interface language (e.g. de, en); default: system locale.</source>
        <translation>Sprache der Oberfläche (z. B. de, en); Standard: Systemsprache.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc" line="58"/>
        <source>Window size for screenshots, WIDTHxHEIGHT.</source>
        <translation>Fenstergröße für Bildschirmfotos, BREITExHÖHE.</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc"/>
        <source>--size %1x%2 is larger than the maximum %3x%3; using %4x%5</source>
        <translation>--size %1x%2 ist größer als das Maximum %3x%3; verwendet wird %4x%5</translation>
    </message>
    <message>
        <location filename="../app/gui/main.cc"/>
        <source>--size &apos;%1&apos; is not a window size: give WIDTHxHEIGHT in pixels, both at least 1, e.g. 1600x1000</source>
        <translation>--size &apos;%1&apos; ist keine Fenstergröße: geben Sie BREITExHÖHE in Pixeln an, beide mindestens 1, z. B. 1600x1000</translation>
    </message>
</context>
</TS>
