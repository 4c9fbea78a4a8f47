<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>Problem</name>
    <message>
        <source>validation option: %1</source>
        <translation>Prüfoption: %1</translation>
    </message>
    <message>
        <source>no CRS (&apos;crs&apos; is empty)</source>
        <translation>kein Koordinatenreferenzsystem (&apos;crs&apos; ist leer)</translation>
    </message>
    <message>
        <source>unknown CRS: %1</source>
        <translation>unbekanntes Koordinatenreferenzsystem: %1</translation>
    </message>
    <message>
        <source>CRS cannot be transformed to WGS84: %1</source>
        <translation>Koordinatenreferenzsystem lässt sich nicht nach WGS84 transformieren: %1</translation>
    </message>
    <message>
        <source>no sensors</source>
        <translation>keine Sensoren</translation>
    </message>
    <message>
        <source>no images</source>
        <translation>keine Bilder</translation>
    </message>
    <message>
        <source>empty id</source>
        <translation>leere Kennung</translation>
    </message>
    <message>
        <source>duplicate sensor id</source>
        <translation>doppelte Sensorkennung</translation>
    </message>
    <message>
        <source>%1</source>
        <translation>%1</translation>
    </message>
    <message>
        <source>empty name</source>
        <translation>leerer Name</translation>
    </message>
    <message>
        <source>duplicate image name (%1 images)</source>
        <translation>doppelter Bildname (%1 Bilder)</translation>
    </message>
    <message>
        <source>no sensor given</source>
        <translation>kein Sensor angegeben</translation>
    </message>
    <message>
        <source>unknown sensor &apos;%1&apos;</source>
        <translation>unbekannter Sensor &apos;%1&apos;</translation>
    </message>
    <message>
        <source>file not found: %1</source>
        <translation>Datei nicht gefunden: %1</translation>
    </message>
    <message>
        <source>is %1x%2 px but sensor &apos;%3&apos; is %4x%5</source>
        <translation>ist %1x%2 px, Sensor &apos;%3&apos; aber %4x%5</translation>
    </message>
    <message>
        <source>unreadable: %1</source>
        <translation>nicht lesbar: %1</translation>
    </message>
    <message>
        <source>no GPS position</source>
        <translation>keine GPS-Position</translation>
    </message>
    <message>
        <source>GPS %1 is %2</source>
        <translation>GPS %1 ist %2</translation>
    </message>
    <message>
        <source>GPS height %1 m is outside the plausible range [%2, %3]</source>
        <translation>GPS-Höhe %1 m liegt außerhalb des plausiblen Bereichs [%2, %3]</translation>
    </message>
    <message>
        <source>GPS longitude/latitude (%1, %2) out of range</source>
        <translation>GPS-Länge/-Breite (%1, %2) außerhalb des gültigen Bereichs</translation>
    </message>
    <message>
        <source>GPS position cannot be transformed from %1: %2</source>
        <translation>GPS-Position lässt sich nicht aus %1 transformieren: %2</translation>
    </message>
    <message>
        <source>GPS sigma[%1] must be a positive number (got %2)</source>
        <translation>GPS-Sigma[%1] muss eine positive Zahl sein (ist %2)</translation>
    </message>
    <message>
        <source>attitude sigma[%1] must be a positive number (got %2)</source>
        <translation>Lage-Sigma[%1] muss eine positive Zahl sein (ist %2)</translation>
    </message>
    <message>
        <source>coordinate sigma[%1] must be a positive number (got %2)</source>
        <translation>Koordinaten-Sigma[%1] muss eine positive Zahl sein (ist %2)</translation>
    </message>
    <message>
        <source>attitude has no angles</source>
        <translation>Lage ohne Winkel</translation>
    </message>
    <message>
        <source>attitude %1 is %2</source>
        <translation>Lagewinkel %1 ist %2</translation>
    </message>
    <message>
        <source>attitude %1 = %2 deg is outside [-%3, %3]</source>
        <translation>Lagewinkel %1 = %2° liegt außerhalb von [-%3, %3]</translation>
    </message>
    <message>
        <source>duplicate point id</source>
        <translation>doppelte Punktkennung</translation>
    </message>
    <message>
        <source>coordinates (%1, %2, %3) are not all numbers</source>
        <translation>Koordinaten (%1, %2, %3) sind nicht alle Zahlen</translation>
    </message>
    <message>
        <source>check point has 1 observation; it needs at least 2 to be intersected and checked</source>
        <translation>Kontrollpunkt hat 1 Beobachtung; zum Vorwärtsschnitt und zur Kontrolle braucht er mindestens 2</translation>
    </message>
    <message>
        <source>check point has %1 observations; it needs at least 2 to be intersected and checked</source>
        <translation>Kontrollpunkt hat %1 Beobachtungen; zum Vorwärtsschnitt und zur Kontrolle braucht er mindestens 2</translation>
    </message>
    <message>
        <source>GCP has no observations and is unused</source>
        <translation>Passpunkt hat keine Beobachtungen und bleibt unbenutzt</translation>
    </message>
    <message>
        <source>names unknown image &apos;%1&apos;</source>
        <translation>nennt unbekanntes Bild &apos;%1&apos;</translation>
    </message>
    <message>
        <source>the point is observed twice in this image</source>
        <translation>der Punkt ist in diesem Bild doppelt gemessen</translation>
    </message>
    <message>
        <source>pixel coordinates (%1, %2) are not numbers</source>
        <translation>Pixelkoordinaten (%1, %2) sind keine Zahlen</translation>
    </message>
    <message>
        <source>sigma_px must be positive (got %1)</source>
        <translation>sigma_px muss positiv sein (ist %1)</translation>
    </message>
    <message>
        <source>pixel (%1, %2) is outside the %3x%4 image</source>
        <translation>Pixel (%1, %2) liegt außerhalb des %3x%4-Bildes</translation>
    </message>
    <message>
        <source>coverage check failed: %1</source>
        <translation>Abdeckungsprüfung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <source>sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>control point</source>
        <translation>Passpunkt</translation>
    </message>
    <message>
        <source>observation</source>
        <translation>Beobachtung</translation>
    </message>
    <message>
        <source>dem</source>
        <translation>DGM</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::AdjacencyMatrixView</name>
    <message>
        <source>No view selection</source>
        <translation>Keine Bildauswahl</translation>
    </message>
    <message>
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
        <source>%1 – %2: not selected</source>
        <translation>%1 – %2: nicht ausgewählt</translation>
    </message>
    <message>
        <source> (selected under the other scene)</source>
        <translation> (in der anderen Szene ausgewählt)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::AdjustmentTab</name>
    <message>
        <source>tie</source>
        <translation>Verknüpfung</translation>
    </message>
    <message>
        <source>GCP</source>
        <translation>GCP</translation>
    </message>
    <message>
        <source>CP</source>
        <translation>CP</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>|r| [px]</source>
        <translation>|r| [px]</translation>
    </message>
    <message>
        <source>dx [px]</source>
        <translation>dx [px]</translation>
    </message>
    <message>
        <source>dy [px]</source>
        <translation>dy [px]</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>inlier</source>
        <translation>gültig</translation>
    </message>
    <message>
        <source>removed</source>
        <translation>entfernt</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>norm</source>
        <translation>Betrag</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <source>max</source>
        <translation>Max.</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>Reprojection [px]</source>
        <translation>Rückprojektion [px]</translation>
    </message>
    <message>
        <source>Check points [m]</source>
        <translation>Kontrollpunkte [m]</translation>
    </message>
    <message>
        <source>GCPs [m]</source>
        <translation>Passpunkte [m]</translation>
    </message>
    <message>
        <source>Per image (worst first)</source>
        <translation>Je Bild (schlechteste zuerst)</translation>
    </message>
    <message>
        <source>Per observation (worst first)</source>
        <translation>Je Messung (schlechteste zuerst)</translation>
    </message>
    <message>
        <source>Adjustment: not yet run. Run the pipeline (Run panel) or open a project whose workspace holds a run.</source>
        <translation>Ausgleichung: noch nicht gerechnet. Starten Sie die Verarbeitung (Bereich „Lauf“) oder öffnen Sie ein Projekt, dessen Arbeitsbereich einen Lauf enthält.</translation>
    </message>
    <message>
        <source>&lt;b&gt;Run %1&lt;/b&gt; (%2) — %3 images, %4 tie points, %5 observations, %6 outliers removed, σ0 = %7; matcher %8, scene %9</source>
        <translation>&lt;b&gt;Lauf %1&lt;/b&gt; (%2) — %3 Bilder, %4 Verknüpfungspunkte, %5 Messungen, %6 Ausreißer entfernt, σ0 = %7; Zuordnung %8, Szene %9</translation>
    </message>
    <message>
        <source>Reprojection residual x</source>
        <translation>Rückprojektionsresiduum x</translation>
    </message>
    <message>
        <source>Reprojection residual y</source>
        <translation>Rückprojektionsresiduum y</translation>
    </message>
    <message>
        <source>Residual scatter</source>
        <translation>Streudiagramm der Residuen</translation>
    </message>
    <message>
        <source>%1 observations; image y axis drawn upwards</source>
        <translation>%1 Messungen; Bild-y-Achse nach oben gezeichnet</translation>
    </message>
    <message>
        <source>Mean residual per image tile</source>
        <translation>Mittleres Residuum je Bildkachel</translation>
    </message>
    <message>
        <source>x [px]</source>
        <translation>x [px]</translation>
    </message>
    <message>
        <source>y [px] (down)</source>
        <translation>y [px] (nach unten)</translation>
    </message>
    <message>
        <source>%1 x %2 tiles; largest mean %3 px, arrows x%4</source>
        <translation>%1 x %2 Kacheln; größtes Mittel %3 px, Pfeile x%4</translation>
    </message>
    <message>
        <source>Radial residual dr against r</source>
        <translation>Radiales Residuum dr über r</translation>
    </message>
    <message>
        <source>r: distance from the principal point [px]</source>
        <translation>r: Abstand vom Bildhauptpunkt [px]</translation>
    </message>
    <message>
        <source>dr [px]</source>
        <translation>dr [px]</translation>
    </message>
    <message>
        <source>mean dr</source>
        <translation>Mittel dr</translation>
    </message>
    <message>
        <source>RMS dr</source>
        <translation>RMS dr</translation>
    </message>
    <message>
        <source>Check point errors (plan view)</source>
        <translation>Kontrollpunktfehler (Grundriss)</translation>
    </message>
    <message>
        <source>East [m]</source>
        <translation>Ost [m]</translation>
    </message>
    <message>
        <source>North [m]</source>
        <translation>Nord [m]</translation>
    </message>
    <message>
        <source>GCP (re-intersected)</source>
        <translation>Passpunkt (neu geschnitten)</translation>
    </message>
    <message>
        <source>camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>horizontal error vectors x%1 (largest %2 m)</source>
        <translation>horizontale Fehlervektoren x%1 (größter %2 m)</translation>
    </message>
    <message>
        <source>Observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <source>RMS [px]</source>
        <translation>RMS [px]</translation>
    </message>
    <message>
        <source>Max [px]</source>
        <translation>Max. [px]</translation>
    </message>
    <message>
        <source>Mean dx [px]</source>
        <translation>Mittel dx [px]</translation>
    </message>
    <message>
        <source>Mean dy [px]</source>
        <translation>Mittel dy [px]</translation>
    </message>
    <message>
        <source>Removed</source>
        <translation>Entfernt</translation>
    </message>
    <message>
        <source>observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <source>residuals</source>
        <translation>Residuen</translation>
    </message>
    <message>
        <source>Gauss σ=%1</source>
        <translation>Gauß σ=%1</translation>
    </message>
    <message>
        <source>Laplace b=%1</source>
        <translation>Laplace b=%1</translation>
    </message>
    <message>
        <source>log-likelihood: Gauss %1, Laplace %2</source>
        <translation>Log-Likelihood: Gauß %1, Laplace %2</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::CompareRunsDialog</name>
    <message>
        <source>Compare run %1 and run %2</source>
        <translation>Lauf %1 und Lauf %2 vergleichen</translation>
    </message>
    <message>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <source>norm</source>
        <translation>Betrag</translation>
    </message>
    <message>
        <source>count</source>
        <translation>Anzahl</translation>
    </message>
    <message>
        <source>x mean</source>
        <translation>x Mittel</translation>
    </message>
    <message>
        <source>x std</source>
        <translation>x Std.-Abw.</translation>
    </message>
    <message>
        <source>x max</source>
        <translation>x Max.</translation>
    </message>
    <message>
        <source>y mean</source>
        <translation>y Mittel</translation>
    </message>
    <message>
        <source>y std</source>
        <translation>y Std.-Abw.</translation>
    </message>
    <message>
        <source>y max</source>
        <translation>y Max.</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <source>outliers removed</source>
        <translation>entfernte Ausreißer</translation>
    </message>
    <message>
        <source>run %1</source>
        <translation>Lauf %1</translation>
    </message>
    <message>
        <source>difference</source>
        <translation>Differenz</translation>
    </message>
    <message>
        <source>Check points [m]</source>
        <translation>Kontrollpunkte [m]</translation>
    </message>
    <message>
        <source>Reprojection [px]</source>
        <translation>Rückprojektion [px]</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>dE [m]</source>
        <translation>dO [m]</translation>
    </message>
    <message>
        <source>dN [m]</source>
        <translation>dN [m]</translation>
    </message>
    <message>
        <source>dU [m]</source>
        <translation>dH [m]</translation>
    </message>
    <message>
        <source>|dC| [m]</source>
        <translation>|dC| [m]</translation>
    </message>
    <message>
        <source>dRotation [°]</source>
        <translation>dRotation [°]</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pose differences&lt;/b&gt; (run %1 − run %2), %3 common images: RMS |dC| %4 m, max %5 m, RMS rotation %6°</source>
        <translation>&lt;b&gt;Posendifferenzen&lt;/b&gt; (Lauf %1 − Lauf %2), %3 gemeinsame Bilder: RMS |dC| %4 m, max. %5 m, RMS Rotation %6°</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::Document</name>
    <message>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <source>Recover autosave</source>
        <translation>Automatische Sicherung wiederherstellen</translation>
    </message>
    <message>
        <source>Place %1 in %2</source>
        <translation>%1 in %2 setzen</translation>
    </message>
    <message>
        <source>Delete observation of %1 in %2</source>
        <translation>Messung von %1 in %2 löschen</translation>
    </message>
    <message>
        <source>Add point %1</source>
        <translation>Punkt %1 hinzufügen</translation>
    </message>
    <message>
        <source>Edit point %1</source>
        <translation>Punkt %1 bearbeiten</translation>
    </message>
    <message>
        <source>Delete point %1</source>
        <translation>Punkt %1 löschen</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ImageTab</name>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>From centre [px]</source>
        <translation>Abstand zur Mitte [px]</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <source>Loupe</source>
        <translation>Lupe</translation>
    </message>
    <message>
        <source>Magnifier next to the cursor (L)</source>
        <translation>Vergrößerung neben dem Mauszeiger (L)</translation>
    </message>
    <message>
        <source>Brightness</source>
        <translation>Helligkeit</translation>
    </message>
    <message>
        <source>Contrast</source>
        <translation>Kontrast</translation>
    </message>
    <message>
        <source>Reset display</source>
        <translation>Anzeige zurücksetzen</translation>
    </message>
    <message>
        <source>Next image</source>
        <translation>Nächstes Bild</translation>
    </message>
    <message>
        <source>Previous image</source>
        <translation>Vorheriges Bild</translation>
    </message>
    <message>
        <source>Jump to suggestion</source>
        <translation>Zum Vorschlag springen</translation>
    </message>
    <message>
        <source>Delete observation</source>
        <translation>Messung löschen</translation>
    </message>
    <message>
        <source>x %1  y %2 px   zoom %3</source>
        <translation>x %1  y %2 px   Zoom %3</translation>
    </message>
    <message>
        <source>No control point selected: all images.</source>
        <translation>Kein Passpunkt gewählt: alle Bilder.</translation>
    </message>
    <message>
        <source>no position (check CRS and poses)</source>
        <translation>keine Position (KBS und Orientierungen prüfen)</translation>
    </message>
    <message>
        <source>from surveyed coordinates</source>
        <translation>aus den vermessenen Koordinaten</translation>
    </message>
    <message>
        <source>from 1 observation at the surveyed height</source>
        <translation>aus 1 Messung in der vermessenen Höhe</translation>
    </message>
    <message>
        <source>triangulated, max. residual %1 px</source>
        <translation>trianguliert, max. Residuum %1 px</translation>
    </message>
    <message>
        <source>Point %1: suggestions %2</source>
        <translation>Punkt %1: Vorschläge %2</translation>
    </message>
    <message>
        <source>placed</source>
        <translation>gesetzt</translation>
    </message>
    <message>
        <source>suggested</source>
        <translation>vorgeschlagen</translation>
    </message>
    <message>
        <source>Opening %1 ...</source>
        <translation>%1 wird geöffnet ...</translation>
    </message>
    <message>
        <source>Cannot open image %1: %2</source>
        <translation>Bild %1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>Image %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <source>Placed %1 in %2 at %3, %4</source>
        <translation>%1 in %2 bei %3, %4 gesetzt</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::MainWindow</name>
    <message>
        <source>CRS of the file (EPSG code, PROJ string, or wgs84 / egm96 / utm):</source>
        <translation>KBS der Datei (EPSG-Code, PROJ-Zeichenkette oder wgs84 / egm96 / utm):</translation>
    </message>
    <message>
        <source>Folder with the images</source>
        <translation>Ordner mit den Bildern</translation>
    </message>
    <message>
        <source>Image list with poses (cancel: GPS from EXIF)</source>
        <translation>Bildliste mit Orientierungen (Abbrechen: GPS aus EXIF)</translation>
    </message>
    <message>
        <source>CSV files (*.csv *.txt);;All files (*)</source>
        <translation>CSV-Dateien (*.csv *.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Poses CRS</source>
        <translation>KBS der Orientierungen</translation>
    </message>
    <message>
        <source>Attitude</source>
        <translation>Lage</translation>
    </message>
    <message>
        <source>Attitude columns: auto, rpy (INS roll/pitch/heading), opk (omega/phi/kappa)</source>
        <translation>Lagespalten: auto, rpy (INS Roll/Nick/Kurs), opk (Omega/Phi/Kappa)</translation>
    </message>
    <message>
        <source>Import images</source>
        <translation>Bilder importieren</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Focal length in pixels (0: from EXIF):</source>
        <translation>Brennweite in Pixeln (0: aus EXIF):</translation>
    </message>
    <message>
        <source>Image list with poses</source>
        <translation>Bildliste mit Orientierungen</translation>
    </message>
    <message>
        <source>Import poses</source>
        <translation>Orientierungen importieren</translation>
    </message>
    <message>
        <source>GPS from EXIF</source>
        <translation>GPS aus EXIF</translation>
    </message>
    <message>
        <source>OpenDroneMap gcp_list.txt</source>
        <translation>OpenDroneMap gcp_list.txt</translation>
    </message>
    <message>
        <source>Control points CSV</source>
        <translation>Passpunkte (CSV)</translation>
    </message>
    <message>
        <source>GCP lists (*.txt);;All files (*)</source>
        <translation>Passpunktlisten (*.txt);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Control point CRS</source>
        <translation>KBS der Passpunkte</translation>
    </message>
    <message>
        <source>Import control points</source>
        <translation>Passpunkte importieren</translation>
    </message>
    <message>
        <source>DEM raster</source>
        <translation>DGM-Raster</translation>
    </message>
    <message>
        <source>Rasters (*.tif *.tiff *.hgt *.dem *.dt1 *.dt2 *.asc *.img);;All files (*)</source>
        <translation>Raster (*.tif *.tiff *.hgt *.dem *.dt1 *.dt2 *.asc *.img);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>EGM96 (orthometric, e.g. SRTM, Copernicus)</source>
        <translation>EGM96 (orthometrisch, z. B. SRTM, Copernicus)</translation>
    </message>
    <message>
        <source>ellipsoidal (WGS84)</source>
        <translation>ellipsoidisch (WGS84)</translation>
    </message>
    <message>
        <source>DEM heights</source>
        <translation>DGM-Höhen</translation>
    </message>
    <message>
        <source>Heights in this DEM are:</source>
        <translation>Die Höhen dieses DGM sind:</translation>
    </message>
    <message>
        <source>Set DEM</source>
        <translation>DGM festlegen</translation>
    </message>
    <message>
        <source>&amp;Images and poses CSV...</source>
        <translation>&amp;Bilder und Orientierungen (CSV)...</translation>
    </message>
    <message>
        <source>&amp;Poses CSV for existing images...</source>
        <translation>&amp;Orientierungen (CSV) für vorhandene Bilder...</translation>
    </message>
    <message>
        <source>GPS from &amp;EXIF</source>
        <translation>GPS aus &amp;EXIF</translation>
    </message>
    <message>
        <source>&amp;Control points CSV...</source>
        <translation>&amp;Passpunkte (CSV)...</translation>
    </message>
    <message>
        <source>OpenDroneMap &amp;gcp_list.txt...</source>
        <translation>OpenDroneMap &amp;gcp_list.txt...</translation>
    </message>
    <message>
        <source>&amp;DEM...</source>
        <translation>&amp;DGM...</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>Scene 3D</source>
        <translation>Szene 3D</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <source>View graph</source>
        <translation>Ansichtsgraph</translation>
    </message>
    <message>
        <source>Adjustment</source>
        <translation>Ausgleichung</translation>
    </message>
    <message>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>Eigenschaften</translation>
    </message>
    <message>
        <source>Problems</source>
        <translation>Probleme</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n Fehler</numerusform>
            <numerusform>%n Fehler</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n Warnung</numerusform>
            <numerusform>%n Warnungen</numerusform>
        </translation>
    </message>
    <message>
        <source>Autosaved to %1</source>
        <translation>Automatisch gesichert in %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <source>&amp;Open...</source>
        <translation>Ö&amp;ffnen...</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Aerotri projects (*.json);;All files (*)</source>
        <translation>Aerotri-Projekte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>Aerotri projects (*.json)</source>
        <translation>Aerotri-Projekte (*.json)</translation>
    </message>
    <message>
        <source>Save &amp;as...</source>
        <translation>Speichern &amp;unter...</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <source>Check image &amp;files</source>
        <translation>Bild&amp;dateien prüfen</translation>
    </message>
    <message>
        <source>&amp;Import</source>
        <translation>&amp;Import</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;Image</source>
        <translation>&amp;Bild</translation>
    </message>
    <message>
        <source>&amp;Scene 3D</source>
        <translation>&amp;Szene 3D</translation>
    </message>
    <message>
        <source>&amp;Control points</source>
        <translation>&amp;Passpunkte</translation>
    </message>
    <message>
        <source>View &amp;graph</source>
        <translation>Ansichts&amp;graph</translation>
    </message>
    <message>
        <source>&amp;Adjustment</source>
        <translation>&amp;Ausgleichung</translation>
    </message>
    <message>
        <source>&amp;Placement</source>
        <translation>P&amp;unktmessung</translation>
    </message>
    <message>
        <source>%1[*] - Aerotri</source>
        <translation>%1[*] - Aerotri</translation>
    </message>
    <message>
        <source>Recover unsaved changes?</source>
        <translation>Ungespeicherte Änderungen wiederherstellen?</translation>
    </message>
    <message>
        <source>An autosave of %1 is newer than the project file. Aerotri may have been closed without saving.

Recover the autosaved changes?</source>
        <translation>Eine automatische Sicherung von %1 ist neuer als die Projektdatei. Aerotri wurde möglicherweise ohne Speichern beendet.

Die automatisch gesicherten Änderungen wiederherstellen?</translation>
    </message>
    <message>
        <source>Recovered autosaved changes from %1</source>
        <translation>Automatisch gesicherte Änderungen aus %1 wiederhergestellt</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation>Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>%1 has unsaved changes. Save them?</source>
        <translation>%1 hat ungespeicherte Änderungen. Speichern?</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>Mittel</translation>
    </message>
    <message>
        <source>median</source>
        <translation>Median</translation>
    </message>
    <message>
        <source>std</source>
        <translation>Std.-Abw.</translation>
    </message>
    <message>
        <source>max</source>
        <translation>Max.</translation>
    </message>
    <message>
        <source>RMS</source>
        <translation>RMS</translation>
    </message>
    <message>
        <source>X [m]</source>
        <translation>X [m]</translation>
    </message>
    <message>
        <source>Y [m]</source>
        <translation>Y [m]</translation>
    </message>
    <message>
        <source>Z [m]</source>
        <translation>Z [m]</translation>
    </message>
    <message>
        <source>norm [m]</source>
        <translation>Betrag [m]</translation>
    </message>
    <message>
        <source>Count:</source>
        <translation>Anzahl:</translation>
    </message>
    <message>
        <source>Aerotri run report</source>
        <translation>Aerotri-Laufbericht</translation>
    </message>
    <message>
        <source>Run %1, %2; project %3; %4 images; matcher %5; scene %6.</source>
        <translation>Lauf %1, %2; Projekt %3; %4 Bilder; Zuordnung %5; Szene %6.</translation>
    </message>
    <message>
        <source>Test-only correspondences synthesized from the ground truth.</source>
        <translation>Nur für Tests: Korrespondenzen aus der Referenz (Ground Truth) erzeugt.</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <source>correspondences (all)</source>
        <translation>Korrespondenzen (alle)</translation>
    </message>
    <message>
        <source>correspondences (verified)</source>
        <translation>Korrespondenzen (verifiziert)</translation>
    </message>
    <message>
        <source>view pairs</source>
        <translation>Bildpaare</translation>
    </message>
    <message>
        <source>prediction error before / px (median)</source>
        <translation>Vorhersagefehler vorher / px (Median)</translation>
    </message>
    <message>
        <source>prediction error after / px (median)</source>
        <translation>Vorhersagefehler nachher / px (Median)</translation>
    </message>
    <message>
        <source>mean observations per point</source>
        <translation>mittlere Messungen je Punkt</translation>
    </message>
    <message>
        <source>iterations</source>
        <translation>Iterationen</translation>
    </message>
    <message>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <source>outliers removed</source>
        <translation>entfernte Ausreißer</translation>
    </message>
    <message>
        <source>GPS bias [m]</source>
        <translation>GPS-Versatz [m]</translation>
    </message>
    <message>
        <source>lever arm [m]</source>
        <translation>Hebelarm [m]</translation>
    </message>
    <message>
        <source>boresight [°]</source>
        <translation>Boresight [°]</translation>
    </message>
    <message>
        <source>total time [s]</source>
        <translation>Gesamtzeit [s]</translation>
    </message>
    <message>
        <source>Reprojection residuals [px]</source>
        <translation>Rückprojektionsresiduen [px]</translation>
    </message>
    <message>
        <source>Check points</source>
        <translation>Kontrollpunkte</translation>
    </message>
    <message>
        <source>GCPs</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <source>Control point errors [m]</source>
        <translation>Fehler der Pass- und Kontrollpunkte [m]</translation>
    </message>
    <message>
        <source>id</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>GCP</source>
        <translation>GCP</translation>
    </message>
    <message>
        <source>CP</source>
        <translation>CP</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Referenz (Ground Truth)</translation>
    </message>
    <message>
        <source>camera position RMSE [m]</source>
        <translation>RMSE Kameraposition [m]</translation>
    </message>
    <message>
        <source>camera rotation RMSE [°]</source>
        <translation>RMSE Kamerarotation [°]</translation>
    </message>
    <message>
        <source>point RMSE [m]</source>
        <translation>RMSE Punkte [m]</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Report as &amp;HTML...</source>
        <translation>Bericht als &amp;HTML...</translation>
    </message>
    <message>
        <source>HTML (*.html)</source>
        <translation>HTML (*.html)</translation>
    </message>
    <message>
        <source>Report as &amp;PDF...</source>
        <translation>Bericht als &amp;PDF...</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Report as &amp;JSON...</source>
        <translation>Bericht als &amp;JSON...</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Adjusted poses CSV (&amp;omega, phi, kappa)...</source>
        <translation>Ausgeglichene Posen als CSV (&amp;Omega, Phi, Kappa)...</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>Adjusted poses CSV (&amp;roll, pitch, heading)...</source>
        <translation>Ausgeglichene Posen als CSV (&amp;Roll, Pitch, Heading)...</translation>
    </message>
    <message>
        <source>Sparse cloud as P&amp;LY...</source>
        <translation>Dünne Punktwolke als P&amp;LY...</translation>
    </message>
    <message>
        <source>PLY (*.ply)</source>
        <translation>PLY (*.ply)</translation>
    </message>
    <message>
        <source>&amp;COLMAP text model...</source>
        <translation>&amp;COLMAP-Textmodell...</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>No run to export: run the pipeline first.</source>
        <translation>Kein Lauf zum Exportieren: bitte zuerst die Verarbeitung starten.</translation>
    </message>
    <message>
        <source>COLMAP model folder</source>
        <translation>Ordner für das COLMAP-Modell</translation>
    </message>
    <message>
        <source>Export failed</source>
        <translation>Export fehlgeschlagen</translation>
    </message>
    <message>
        <source>Pair</source>
        <translation>Paar</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>E&amp;xport</source>
        <translation>E&amp;xport</translation>
    </message>
    <message>
        <source>&amp;Pair inspector</source>
        <translation>&amp;Paaransicht</translation>
    </message>
    <message>
        <source>Reviewing run %1</source>
        <translation>Lauf %1 wird geprüft</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PairTab</name>
    <message>
        <source>No pair: click a cell of the adjacency matrix (View graph).</source>
        <translation>Kein Paar: Klicken Sie auf eine Zelle der Adjazenzmatrix (Bildgraph).</translation>
    </message>
    <message>
        <source>Matcher whose stored matches are shown</source>
        <translation>Zuordnungsverfahren, dessen gespeicherte Zuordnungen gezeigt werden</translation>
    </message>
    <message>
        <source>Show rejected</source>
        <translation>Verworfene zeigen</translation>
    </message>
    <message>
        <source>Descriptor matches (FLANN, ratio test) that failed verification or were not found by the guided matcher</source>
        <translation>Deskriptor-Zuordnungen (FLANN, Ratio-Test), die die Verifikation nicht bestanden oder vom geführten Verfahren nicht gefunden wurden</translation>
    </message>
    <message>
        <source>Prediction errors</source>
        <translation>Vorhersagefehler</translation>
    </message>
    <message>
        <source>Vector from the position predicted by the measured poses and the ground plane to the matched position</source>
        <translation>Vektor von der aus gemessenen Posen und Geländeebene vorhergesagten zur zugeordneten Position</translation>
    </message>
    <message>
        <source>Matches of</source>
        <translation>Zuordnungen von</translation>
    </message>
    <message>
        <source>Circles: verified matches (same colour in both images); red crosses: rejected; hover a feature for its partner, the epipolar line (cyan) and the prediction window (magenta); yellow: prediction error vectors.</source>
        <translation>Kreise: verifizierte Zuordnungen (gleiche Farbe in beiden Bildern); rote Kreuze: verworfen; Maus über ein Merkmal zeigt den Partner, die Epipolarlinie (cyan) und das Vorhersagefenster (magenta); gelb: Vorhersagefehler-Vektoren.</translation>
    </message>
    <message>
        <source>Loading the pair and matching its rejected candidates...</source>
        <translation>Paar wird geladen, verworfene Kandidaten werden zugeordnet...</translation>
    </message>
    <message>
        <source>Loading the pair...</source>
        <translation>Paar wird geladen...</translation>
    </message>
    <message>
        <source>%1 features / %2 features; %3 verified matches (%4)</source>
        <translation>%1 Merkmale / %2 Merkmale; %3 verifizierte Zuordnungen (%4)</translation>
    </message>
    <message>
        <source>none stored for %1</source>
        <translation>keine gespeichert für %1</translation>
    </message>
    <message>
        <source>; %1 rejected</source>
        <translation>; %1 verworfen</translation>
    </message>
    <message>
        <source>; F from verification</source>
        <translation>; F aus der Verifikation</translation>
    </message>
    <message>
        <source>; F from the measured poses</source>
        <translation>; F aus den gemessenen Posen</translation>
    </message>
    <message>
        <source>; no epipolar geometry</source>
        <translation>; keine Epipolargeometrie</translation>
    </message>
    <message>
        <source>; median prediction error %1 px (measured poses, ground plane)</source>
        <translation>; Median des Vorhersagefehlers %1 px (gemessene Posen, Geländeebene)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PointsModel</name>
    <message>
        <source>ID</source>
        <translation>ID</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>X / East / Lon</source>
        <translation>X / Rechtswert / Länge</translation>
    </message>
    <message>
        <source>Y / North / Lat</source>
        <translation>Y / Hochwert / Breite</translation>
    </message>
    <message>
        <source>Z / Height</source>
        <translation>Z / Höhe</translation>
    </message>
    <message>
        <source>σX [m]</source>
        <translation>σX [m]</translation>
    </message>
    <message>
        <source>σY [m]</source>
        <translation>σY [m]</translation>
    </message>
    <message>
        <source>σZ [m]</source>
        <translation>σZ [m]</translation>
    </message>
    <message>
        <source>Observations</source>
        <translation>Messungen</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>empty id</source>
        <translation>leere ID</translation>
    </message>
    <message>
        <source>duplicate id</source>
        <translation>doppelte ID</translation>
    </message>
    <message>
        <source>coordinates not finite</source>
        <translation>Koordinaten nicht endlich</translation>
    </message>
    <message>
        <source>sigma must be positive</source>
        <translation>Sigma muss positiv sein</translation>
    </message>
    <message numerus="yes">
        <source>%n observation(s), needs 2</source>
        <translation>
            <numerusform>%n Messung, mindestens 2 nötig</numerusform>
            <numerusform>%n Messungen, mindestens 2 nötig</numerusform>
        </translation>
    </message>
    <message>
        <source>triangulated %1 m from surveyed (measured poses)</source>
        <translation>trianguliert %1 m von der Vermessung entfernt (gemessene Orientierungen)</translation>
    </message>
    <message>
        <source>A point id cannot be empty.</source>
        <translation>Eine Punkt-ID darf nicht leer sein.</translation>
    </message>
    <message>
        <source>Point id &apos;%1&apos; is already used.</source>
        <translation>Die Punkt-ID &apos;%1&apos; ist schon vergeben.</translation>
    </message>
    <message>
        <source>Type must be &apos;gcp&apos; or &apos;cp&apos;, not &apos;%1&apos;.</source>
        <translation>Der Typ muss &apos;gcp&apos; oder &apos;cp&apos; sein, nicht &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a finite number.</source>
        <translation>&apos;%1&apos; ist keine endliche Zahl.</translation>
    </message>
    <message>
        <source>A sigma must be positive (got %1).</source>
        <translation>Ein Sigma muss positiv sein (erhalten: %1).</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PointsTab</name>
    <message>
        <source>Add GCP</source>
        <translation>Passpunkt hinzufügen</translation>
    </message>
    <message>
        <source>Add check point</source>
        <translation>Kontrollpunkt hinzufügen</translation>
    </message>
    <message>
        <source>Delete point</source>
        <translation>Punkt löschen</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ProblemsList</name>
    <message>
        <source>Severity</source>
        <translation>Schwere</translation>
    </message>
    <message>
        <source>Item</source>
        <translation>Element</translation>
    </message>
    <message>
        <source>Problem</source>
        <translation>Problem</translation>
    </message>
    <message>
        <source>error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>Warnung</translation>
    </message>
    <message>
        <source>footprint reaches outside the DEM (the plane is used there)</source>
        <translation>Bildfußabdruck reicht über das DGM hinaus (dort wird die Ebene verwendet)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ProjectTree</name>
    <message>
        <source>Item</source>
        <translation>Element</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <source>%1 x %2 px, f %3 px</source>
        <translation>%1 x %2 px, f %3 px</translation>
    </message>
    <message>
        <source>Images</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
    <message>
        <source> + attitude</source>
        <translation> + Lage</translation>
    </message>
    <message>
        <source>no GPS</source>
        <translation>kein GPS</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message numerus="yes">
        <source>%1, %n observation(s)</source>
        <translation>
            <numerusform>%1, %n Messung</numerusform>
            <numerusform>%1, %n Messungen</numerusform>
        </translation>
    </message>
    <message>
        <source>GCP</source>
        <translation>Passpunkt</translation>
    </message>
    <message>
        <source>check point</source>
        <translation>Kontrollpunkt</translation>
    </message>
    <message>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::PropertiesView</name>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>%1 x %2 px</source>
        <translation>%1 x %2 px</translation>
    </message>
    <message>
        <source>Focal length</source>
        <translation>Brennweite</translation>
    </message>
    <message>
        <source>%1 px</source>
        <translation>%1 px</translation>
    </message>
    <message>
        <source>Principal point</source>
        <translation>Bildhauptpunkt</translation>
    </message>
    <message>
        <source>%1, %2 px</source>
        <translation>%1, %2 px</translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation>Verzeichnung</translation>
    </message>
    <message>
        <source>Image</source>
        <translation>Bild</translation>
    </message>
    <message>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Group</source>
        <translation>Gruppe</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
    <message>
        <source>Roll, pitch, heading</source>
        <translation>Roll, Nick, Kurs</translation>
    </message>
    <message>
        <source>Omega, phi, kappa</source>
        <translation>Omega, Phi, Kappa</translation>
    </message>
    <message>
        <source>Centre (ENU)</source>
        <translation>Zentrum (ENU)</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>Orientierung</translation>
    </message>
    <message>
        <source>none (needs GPS and attitude)</source>
        <translation>keine (braucht GPS und Lage)</translation>
    </message>
    <message>
        <source>Point</source>
        <translation>Punkt</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Typ</translation>
    </message>
    <message>
        <source>ground control point</source>
        <translation>Passpunkt</translation>
    </message>
    <message>
        <source>check point</source>
        <translation>Kontrollpunkt</translation>
    </message>
    <message>
        <source>Coordinates</source>
        <translation>Koordinaten</translation>
    </message>
    <message>
        <source>Sigma</source>
        <translation>Sigma</translation>
    </message>
    <message>
        <source>in %1</source>
        <translation>in %1</translation>
    </message>
    <message>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <source>Heights</source>
        <translation>Höhen</translation>
    </message>
    <message>
        <source>Project</source>
        <translation>Projekt</translation>
    </message>
    <message>
        <source>CRS</source>
        <translation>KBS</translation>
    </message>
    <message>
        <source>ENU origin</source>
        <translation>ENU-Ursprung</translation>
    </message>
    <message>
        <source>Georeference</source>
        <translation>Georeferenz</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>Sensoren</translation>
    </message>
    <message>
        <source>Images</source>
        <translation>Bilder</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <source>Ground plane height</source>
        <translation>Höhe der Bodenebene</translation>
    </message>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::RunPanel</name>
    <message>
        <source>Features</source>
        <translation>Merkmale</translation>
    </message>
    <message>
        <source>View selection</source>
        <translation>Bildauswahl</translation>
    </message>
    <message>
        <source>Matching</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <source>Triangulation</source>
        <translation>Triangulation</translation>
    </message>
    <message>
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <source>Adjustment</source>
        <translation>Ausgleichung</translation>
    </message>
    <message>
        <source>What to run</source>
        <translation>Was gerechnet wird</translation>
    </message>
    <message>
        <source>Features, view selection and matching</source>
        <translation>Merkmale, Bildauswahl und Zuordnung</translation>
    </message>
    <message>
        <source>Off: triangulate and adjust the matches already stored in the workspace.</source>
        <translation>Aus: die bereits im Arbeitsbereich gespeicherten Zuordnungen triangulieren und ausgleichen.</translation>
    </message>
    <message>
        <source>Triangulation and adjustment</source>
        <translation>Triangulation und Ausgleichung</translation>
    </message>
    <message>
        <source>Off: only match (nothing is stored as a run).</source>
        <translation>Aus: nur zuordnen (es wird kein Lauf gespeichert).</translation>
    </message>
    <message>
        <source>Ground plane</source>
        <translation>Geländeebene</translation>
    </message>
    <message>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <source>FLANN k-d tree (baseline)</source>
        <translation>FLANN k-d-Baum (Referenz)</translation>
    </message>
    <message>
        <source>FLANN k-means</source>
        <translation>FLANN k-Means</translation>
    </message>
    <message>
        <source>FLANN auto-tuned</source>
        <translation>FLANN automatisch abgestimmt</translation>
    </message>
    <message>
        <source>Guided: homography</source>
        <translation>Geführt: Homographie</translation>
    </message>
    <message>
        <source>Guided: DEM</source>
        <translation>Geführt: DGM</translation>
    </message>
    <message>
        <source>Reconstructing</source>
        <translation>Rekonstruierend</translation>
    </message>
    <message>
        <source>Matcher</source>
        <translation>Zuordnung</translation>
    </message>
    <message>
        <source>Cost terms</source>
        <translation>Kostenterme</translation>
    </message>
    <message>
        <source>Term</source>
        <translation>Term</translation>
    </message>
    <message>
        <source>Sigma</source>
        <translation>Sigma</translation>
    </message>
    <message>
        <source>Robust loss</source>
        <translation>Robuste Verlustfunktion</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>Skala</translation>
    </message>
    <message>
        <source>Reprojection</source>
        <translation>Rückprojektion</translation>
    </message>
    <message>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
    <message>
        <source>INS attitude</source>
        <translation>INS-Lage</translation>
    </message>
    <message>
        <source>Mounting priors</source>
        <translation>Einbau-Vorinformation</translation>
    </message>
    <message>
        <source>Camera groups</source>
        <translation>Kameragruppen</translation>
    </message>
    <message>
        <source>GCP</source>
        <translation>GCP</translation>
    </message>
    <message>
        <source>squared</source>
        <translation>quadratisch</translation>
    </message>
    <message>
        <source>Huber</source>
        <translation>Huber</translation>
    </message>
    <message>
        <source>pseudo-Huber</source>
        <translation>Pseudo-Huber</translation>
    </message>
    <message>
        <source>Cauchy</source>
        <translation>Cauchy</translation>
    </message>
    <message>
        <source>Blake-Zisserman</source>
        <translation>Blake-Zisserman</translation>
    </message>
    <message>
        <source>corrupted Gaussian</source>
        <translation>gestörte Gauß-Verteilung</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <source>per image</source>
        <translation>je Bild</translation>
    </message>
    <message>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <source>see free parameters</source>
        <translation>siehe freie Parameter</translation>
    </message>
    <message>
        <source>point sigmas</source>
        <translation>Punkt-Sigmas</translation>
    </message>
    <message>
        <source>Loss scale in sigmas of the whitened residual</source>
        <translation>Skala der Verlustfunktion in Sigma des normierten Residuums</translation>
    </message>
    <message>
        <source>Free parameters</source>
        <translation>Freie Parameter</translation>
    </message>
    <message>
        <source>fixed</source>
        <translation>fest</translation>
    </message>
    <message>
        <source>one per block</source>
        <translation>einer je Block</translation>
    </message>
    <message>
        <source>one per flight</source>
        <translation>einer je Flug</translation>
    </message>
    <message>
        <source>GPS bias</source>
        <translation>GPS-Versatz</translation>
    </message>
    <message>
        <source>GPS drift</source>
        <translation>GPS-Drift</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Bias and drift per image group</source>
        <translation>Versatz und Drift je Bildgruppe</translation>
    </message>
    <message>
        <source>Lever arm</source>
        <translation>Hebelarm</translation>
    </message>
    <message>
        <source>Boresight</source>
        <translation>Boresight</translation>
    </message>
    <message>
        <source>Focal length</source>
        <translation>Brennweite</translation>
    </message>
    <message>
        <source>Principal point</source>
        <translation>Bildhauptpunkt</translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation>Verzeichnung</translation>
    </message>
    <message>
        <source>Add GPS bias and boresight when &gt;= 3 GCPs carry them</source>
        <translation>GPS-Versatz und Boresight schätzen, wenn &gt;= 3 Passpunkte sie tragen</translation>
    </message>
    <message>
        <source>Outlier removal</source>
        <translation>Ausreißerentfernung</translation>
    </message>
    <message>
        <source>Rounds</source>
        <translation>Durchgänge</translation>
    </message>
    <message>
        <source>Max reprojection error</source>
        <translation>Max. Rückprojektionsfehler</translation>
    </message>
    <message>
        <source>Max scene distance</source>
        <translation>Max. Abstand zur Szene</translation>
    </message>
    <message>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <source>Min observations per point</source>
        <translation>Min. Messungen je Punkt</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Läufe</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>Created</source>
        <translation>Erstellt</translation>
    </message>
    <message>
        <source>Reproj. RMS</source>
        <translation>Rückproj. RMS</translation>
    </message>
    <message>
        <source>CP RMSE H/V</source>
        <translation>CP RMSE H/V</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <source>Compare two</source>
        <translation>Zwei vergleichen</translation>
    </message>
    <message>
        <source>Use its settings</source>
        <translation>Seine Einstellungen übernehmen</translation>
    </message>
    <message>
        <source>Select exactly two runs to compare.</source>
        <translation>Wählen Sie genau zwei Läufe zum Vergleichen.</translation>
    </message>
    <message>
        <source>Save the project first: runs are stored in its workspace.</source>
        <translation>Speichern Sie zuerst das Projekt: Läufe werden in seinem Arbeitsbereich gespeichert.</translation>
    </message>
    <message>
        <source>The project has no images.</source>
        <translation>Das Projekt hat keine Bilder.</translation>
    </message>
    <message>
        <source>stored</source>
        <translation>gespeichert</translation>
    </message>
    <message>
        <source>Running...</source>
        <translation>Läuft...</translation>
    </message>
    <message>
        <source>Cancelling...</source>
        <translation>Wird abgebrochen...</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>ETA %1</source>
        <translation>Rest %1</translation>
    </message>
    <message>
        <source>Cancelled. The workspace is as it was before the cancelled stage.</source>
        <translation>Abgebrochen. Der Arbeitsbereich ist wie vor dem abgebrochenen Schritt.</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>Run failed: %1</source>
        <translation>Lauf fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>%1 images, %2 points, %3 observations, %4 outliers removed</source>
        <translation>%1 Bilder, %2 Punkte, %3 Messungen, %4 Ausreißer entfernt</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::SceneTab</name>
    <message>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Kameras</translation>
    </message>
    <message>
        <source>Footprints</source>
        <translation>Bildabdeckungen</translation>
    </message>
    <message>
        <source>Control points</source>
        <translation>Passpunkte</translation>
    </message>
    <message>
        <source>Labels</source>
        <translation>Beschriftungen</translation>
    </message>
    <message>
        <source>Sparse cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <source>Left drag: rotate, right drag: pan, wheel: zoom, click a camera: open its image</source>
        <translation>Links ziehen: drehen, rechts ziehen: verschieben, Rad: zoomen, Kamera anklicken: Bild öffnen</translation>
    </message>
    <message>
        <source>Error ellipsoids</source>
        <translation>Fehlerellipsoide</translation>
    </message>
    <message>
        <source>Adjusted poses</source>
        <translation>Ausgeglichene Orientierungen</translation>
    </message>
    <message>
        <source>Cameras at the poses of the adjustment (off: GPS/INS poses)</source>
        <translation>Kameras in den Orientierungen der Ausgleichung (aus: GPS/INS-Orientierungen)</translation>
    </message>
    <message>
        <source> Colour cloud by </source>
        <translation> Punktwolke einfärben nach </translation>
    </message>
    <message>
        <source>height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>reprojection error</source>
        <translation>Rückprojektionsfehler</translation>
    </message>
    <message>
        <source>track length</source>
        <translation>Spurlänge</translation>
    </message>
    <message>
        <source> Ellipsoid scale </source>
        <translation> Ellipsoid-Maßstab </translation>
    </message>
    <message>
        <source>auto</source>
        <translation>automatisch</translation>
    </message>
    <message>
        <source>× %1</source>
        <translation>× %1</translation>
    </message>
    <message>
        <source>Magnification of the 1-sigma error ellipsoids</source>
        <translation>Vergrößerung der 1-Sigma-Fehlerellipsoide</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Höhe (m)</translation>
    </message>
    <message>
        <source>Reprojection error (px)</source>
        <translation>Rückprojektionsfehler (px)</translation>
    </message>
    <message>
        <source>Track length (images)</source>
        <translation>Spurlänge (Bilder)</translation>
    </message>
    <message>
        <source>1-sigma error ellipsoids, magnified %1x (blue: camera centres, orange: control points)</source>
        <translation>1-Sigma-Fehlerellipsoide, %1-fach vergrößert (blau: Projektionszentren, orange: Pass- und Kontrollpunkte)</translation>
    </message>
</context>
<context>
    <name>aerotri::gui::ViewGraphTab</name>
    <message>
        <source>Ground plane</source>
        <translation>Geländeebene</translation>
    </message>
    <message>
        <source>DEM</source>
        <translation>DGM</translation>
    </message>
    <message>
        <source>Run view selection</source>
        <translation>Bildauswahl rechnen</translation>
    </message>
    <message>
        <source>Select the view pairs for this scene (stored in the workspace)</source>
        <translation>Bildpaare für diese Szene auswählen (im Arbeitsbereich gespeichert)</translation>
    </message>
    <message>
        <source>Scene:</source>
        <translation>Szene:</translation>
    </message>
    <message>
        <source>Cells: O_ij from white (0) to blue (1); orange frame: selected only under the other scene; red frame: only under this one. Hover for O_ij and α_ij, click to inspect.</source>
        <translation>Zellen: O_ij von weiß (0) bis blau (1); orangefarbener Rahmen: nur in der anderen Szene ausgewählt; roter Rahmen: nur in dieser. Maus darüber zeigt O_ij und α_ij, Klick öffnet das Paar.</translation>
    </message>
    <message>
        <source>Recompute</source>
        <translation>Neu rechnen</translation>
    </message>
    <message>
        <source>Geometry graph (plan view)</source>
        <translation>Geometriegraph (Grundriss)</translation>
    </message>
    <message>
        <source>East [m]</source>
        <translation>Ost [m]</translation>
    </message>
    <message>
        <source>North [m]</source>
        <translation>Nord [m]</translation>
    </message>
    <message>
        <source>The project has no DEM.</source>
        <translation>Das Projekt hat kein DGM.</translation>
    </message>
    <message>
        <source>No view selection for this scene yet.</source>
        <translation>Für diese Szene gibt es noch keine Bildauswahl.</translation>
    </message>
    <message>
        <source>%1 images, %2 pairs selected of %3 candidates (O_ij &gt; %4, α_ij ≤ %5°)</source>
        <translation>%1 Bilder, %2 Paare aus %3 Kandidaten ausgewählt (O_ij &gt; %4, α_ij ≤ %5°)</translation>
    </message>
    <message>
        <source>; vs. %1: %2 only here, %3 only there</source>
        <translation>; gegenüber %1: %2 nur hier, %3 nur dort</translation>
    </message>
    <message>
        <source>plane</source>
        <translation>Ebene</translation>
    </message>
    <message>
        <source>pair (opacity = O_ij)</source>
        <translation>Paar (Deckkraft = O_ij)</translation>
    </message>
    <message>
        <source>camera</source>
        <translation>Kamera</translation>
    </message>
    <message>
        <source>View selection failed: %1</source>
        <translation>Bildauswahl fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Selecting views...</source>
        <translation>Bilder werden ausgewählt...</translation>
    </message>
</context>
<context>
    <name>aerotri::widgets::ImageView</name>
    <message>
        <source>No image</source>
        <translation>Kein Bild</translation>
    </message>
</context>
<context>
    <name>aerotri::widgets::PlotView</name>
    <message>
        <source>Right-click to save the plot as PNG or SVG</source>
        <translation>Rechtsklick speichert das Diagramm als PNG oder SVG</translation>
    </message>
    <message>
        <source>Save plot as PNG or SVG...</source>
        <translation>Diagramm als PNG oder SVG speichern...</translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation>Diagramm speichern</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG-Bild (*.png);;SVG-Zeichnung (*.svg)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Aerial triangulation workstation</source>
        <translation>Arbeitsplatz für Aerotriangulation</translation>
    </message>
    <message>
        <source>Project file to open.</source>
        <translation>Zu öffnende Projektdatei.</translation>
    </message>
    <message>
        <source>View to show: image, scene, points.</source>
        <translation>Anzuzeigende Ansicht: image, scene, points.</translation>
    </message>
    <message>
        <source>Render the view into this PNG and exit.</source>
        <translation>Die Ansicht in diese PNG-Datei rendern und beenden.</translation>
    </message>
    <message>
        <source>Image to show in the image view.</source>
        <translation>Im Bildfenster anzuzeigendes Bild.</translation>
    </message>
    <message>
        <source>Control point to select and centre on.</source>
        <translation>Auszuwählender und zu zentrierender Passpunkt.</translation>
    </message>
    <message>
        <source>User interface language (e.g. de, en); default: system locale.</source>
        <translation>Sprache der Oberfläche (z. B. de, en); Standard: Systemsprache.</translation>
    </message>
    <message>
        <source>Window size for screenshots, WIDTHxHEIGHT.</source>
        <translation>Fenstergröße für Bildschirmfotos, BREITExHÖHE.</translation>
    </message>
</context>
</TS>
