<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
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
        <source>View graph: not yet run.
Run view selection to see which images overlap.</source>
        <translation>Ansichtsgraph: noch nicht berechnet.
Führen Sie die Bildauswahl aus, um zu sehen, welche Bilder sich überlappen.</translation>
    </message>
    <message>
        <source>View graph</source>
        <translation>Ansichtsgraph</translation>
    </message>
    <message>
        <source>Adjustment: not yet run.
Run the bundle adjustment to see residuals and check point errors.</source>
        <translation>Ausgleichung: noch nicht berechnet.
Führen Sie die Bündelausgleichung aus, um Residuen und Kontrollpunktfehler zu sehen.</translation>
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
        <translation><numerusform>%n Fehler</numerusform><numerusform>%n Fehler</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation><numerusform>%n Warnung</numerusform><numerusform>%n Warnungen</numerusform></translation>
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
        <translation><numerusform>%n Messung, mindestens 2 nötig</numerusform><numerusform>%n Messungen, mindestens 2 nötig</numerusform></translation>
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
        <source>Point id '%1' is already used.</source>
        <translation>Die Punkt-ID '%1' ist schon vergeben.</translation>
    </message>
    <message>
        <source>Type must be 'gcp' or 'cp', not '%1'.</source>
        <translation>Der Typ muss 'gcp' oder 'cp' sein, nicht '%1'.</translation>
    </message>
    <message>
        <source>'%1' is not a finite number.</source>
        <translation>'%1' ist keine endliche Zahl.</translation>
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
        <translation><numerusform>%1, %n Messung</numerusform><numerusform>%1, %n Messungen</numerusform></translation>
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
</context>
<context>
    <name>aerotri::widgets::ImageView</name>
    <message>
        <source>No image</source>
        <translation>Kein Bild</translation>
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