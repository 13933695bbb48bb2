<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it">
  <context>
    <name>SlopeChange</name>
    <message>
      <source>Change Series</source>
      <translation>Serie di variazioni</translation>
    </message>
    <message>
      <source>epochs,series,monitoring,rate,velocity,early warning,alert,time,zones,landslide</source>
      <translation>epoche,serie,monitoraggio,velocità,tasso,preallerta,allerta,tempo,zone,frana</translation>
    </message>
    <message>
      <source>Reference cloud (first survey)</source>
      <translation>Nuvola di riferimento (primo rilievo)</translation>
    </message>
    <message>
      <source>Later surveys (point cloud layers or files)</source>
      <translation>Rilievi successivi (layer o file di nuvole di punti)</translation>
    </message>
    <message>
      <source>Survey dates YYYY-MM-DD, reference first, then the later surveys in the order given (empty: read from the files' headers)</source>
      <translation>Date dei rilievi AAAA-MM-GG, prima il riferimento, poi i rilievi successivi nell'ordine dato (vuoto: lette dalle intestazioni dei file)</translation>
    </message>
    <message>
      <source>Folder for the period clouds</source>
      <translation>Cartella per le nuvole dei periodi</translation>
    </message>
    <message>
      <source>Zones of every period</source>
      <translation>Zone di ogni periodo</translation>
    </message>
    <message>
      <source>Zone evolution table</source>
      <translation>Tabella dell'evoluzione delle zone</translation>
    </message>
    <message>
      <source>Periods</source>
      <translation>Periodi</translation>
    </message>
    <message>
      <source>Zones followed</source>
      <translation>Zone seguite</translation>
    </message>
    <message>
      <source>Give at least one later survey (EPOCHS) to compare with the reference.</source>
      <translation>Indicate almeno un rilievo successivo (EPOCHS) da confrontare con il riferimento.</translation>
    </message>
    <message>
      <source>The folder for the period clouds {} cannot be made: {} is a file. Choose a folder.</source>
      <translation>Impossibile creare la cartella per le nuvole dei periodi {}: {} è un file. Scegliete una cartella.</translation>
    </message>
    <message>
      <source>The survey file {} does not exist. Check the path.</source>
      <translation>Il file del rilievo {} non esiste. Controllate il percorso.</translation>
    </message>
    <message>
      <source>Classify Vegetation</source>
      <translation>Classificazione della vegetazione</translation>
    </message>
    <message>
      <source>vegetation,ground,rock,canupo,classification,dimensionality,multi-scale,training</source>
      <translation>vegetazione,terreno,roccia,canupo,classificazione,dimensionalità,multiscala,addestramento</translation>
    </message>
    <message>
      <source>Point cloud to classify</source>
      <translation>Nuvola di punti da classificare</translation>
    </message>
    <message>
      <source>Training cloud (classified: 2 ground or rock, 3 to 5 vegetation)</source>
      <translation>Nuvola di addestramento (classificata: 2 terreno o roccia, da 3 a 5 vegetazione)</translation>
    </message>
    <message>
      <source>Training areas (polygons over the input)</source>
      <translation>Aree di addestramento (poligoni sopra l'input)</translation>
    </message>
    <message>
      <source>Classified cloud</source>
      <translation>Nuvola classificata</translation>
    </message>
    <message>
      <source>Class field of the training areas (2 ground or rock, 3 to 5 vegetation)</source>
      <translation>Campo della classe delle aree di addestramento (2 terreno o roccia, da 3 a 5 vegetazione)</translation>
    </message>
    <message>
      <source>Saved classifier (instead of training examples)</source>
      <translation>Classificatore salvato (al posto degli esempi di addestramento)</translation>
    </message>
    <message>
      <source>Trained classifier (to reuse on later surveys)</source>
      <translation>Classificatore addestrato (da riusare sui rilievi successivi)</translation>
    </message>
    <message>
      <source>Ground or rock points</source>
      <translation>Punti di terreno o roccia</translation>
    </message>
    <message>
      <source>Vegetation points</source>
      <translation>Punti di vegetazione</translation>
    </message>
    <message>
      <source>Cross-validated accuracy on the examples (0 to 1)</source>
      <translation>Accuratezza in validazione incrociata sugli esempi (da 0 a 1)</translation>
    </message>
    <message>
      <source>Give exactly one source of the classes: a saved classifier (CLASSIFIER), a classified training cloud (TRAINING_CLOUD) or training areas drawn over the input (TRAINING_AREAS with CLASS_FIELD).</source>
      <translation>Date una sola fonte delle classi: un classificatore salvato (CLASSIFIER), una nuvola di addestramento classificata (TRAINING_CLOUD) o aree di addestramento disegnate sopra l'input (TRAINING_AREAS con CLASS_FIELD).</translation>
    </message>
    <message>
      <source>{:,} ground or rock points, {:,} vegetation points</source>
      <translation>{:,} punti di terreno o roccia, {:,} punti di vegetazione</translation>
    </message>
    <message>
      <source>The training cloud has no classification: classify its ground or rock (2) and vegetation (3 to 5), or draw training areas instead.</source>
      <translation>La nuvola di addestramento non ha classificazione: classificate il terreno o la roccia (2) e la vegetazione (da 3 a 5), oppure disegnate aree di addestramento.</translation>
    </message>
    <message>
      <source>Classifier read from {}</source>
      <translation>Classificatore letto da {}</translation>
    </message>
    <message>
      <source>Clean Cloud</source>
      <translation>Pulizia della nuvola</translation>
    </message>
    <message>
      <source>cleaning,filter,outlier,noise,sor,vegetation,classification,returns,point cloud</source>
      <translation>cleaning,filter,outlier,noise,sor,vegetation,classification,returns,point cloud,pulizia,filtro,punti anomali,rumore,vegetazione,classificazione,ritorni,nuvola di punti</translation>
    </message>
    <message>
      <source>Survey to clean</source>
      <translation>Rilievo da pulire</translation>
    </message>
    <message>
      <source>Cleaned cloud</source>
      <translation>Nuvola pulita</translation>
    </message>
    <message>
      <source>Removed points (with their reason)</source>
      <translation>Punti rimossi (con il motivo)</translation>
    </message>
    <message>
      <source>Limit of statistical outlier removal (m)</source>
      <translation>Limite della rimozione statistica dei punti anomali (m)</translation>
    </message>
    <message>
      <source>Cluster Zones</source>
      <translation>Zone per raggruppamento</translation>
    </message>
    <message>
      <source>cluster,zones,hazard map,detachment,deformation,area,volume,rockfall,landslide</source>
      <translation>raggruppamento,zone,carta della pericolosità,distacco,nicchia,deformazione,area,volume,crollo,frana</translation>
    </message>
    <message>
      <source>Normal Distance output</source>
      <translation>Output di Distanza Normale</translation>
    </message>
    <message>
      <source>Level of detection (m)</source>
      <translation>Livello di rilevabilità (m)</translation>
    </message>
    <message>
      <source>Cloud with zone_id</source>
      <translation>Nuvola con zone_id</translation>
    </message>
    <message>
      <source>Zones</source>
      <translation>Zone</translation>
    </message>
    <message>
      <source>Negative zones (detachment / depletion)</source>
      <translation>Zone negative (distacco / svuotamento)</translation>
    </message>
    <message>
      <source>Positive zones (deformation / accumulation)</source>
      <translation>Zone positive (deformazione / accumulo)</translation>
    </message>
    <message>
      <source>Total area of the negative zones (m²)</source>
      <translation>Area totale delle zone negative (m²)</translation>
    </message>
    <message>
      <source>Total area of the positive zones (m²)</source>
      <translation>Area totale delle zone positive (m²)</translation>
    </message>
    <message>
      <source>Total volume of the negative zones (m³)</source>
      <translation>Volume totale delle zone negative (m³)</translation>
    </message>
    <message>
      <source>Total volume of the positive zones (m³)</source>
      <translation>Volume totale delle zone positive (m³)</translation>
    </message>
    <message>
      <source>Ground Filter</source>
      <translation>Filtro del terreno</translation>
    </message>
    <message>
      <source>ground,vegetation,filter,smrf,csf,classification,dtm,bare earth,point cloud</source>
      <translation>terreno,vegetazione,filtro,smrf,csf,classificazione,dtm,suolo nudo,nuvola di punti</translation>
    </message>
    <message>
      <source>Point cloud (survey)</source>
      <translation>Nuvola di punti (rilievo)</translation>
    </message>
    <message>
      <source>Classified cloud (2 ground, 1 other)</source>
      <translation>Nuvola classificata (2 terreno, 1 altro)</translation>
    </message>
    <message>
      <source>Ground points</source>
      <translation>Punti di terreno</translation>
    </message>
    <message>
      <source>Other points</source>
      <translation>Altri punti</translation>
    </message>
    <message>
      <source>{:,} ground points, {:,} other points</source>
      <translation>{:,} punti di terreno, {:,} altri punti</translation>
    </message>
    <message>
      <source>Level of Detection</source>
      <translation>Livello di rilevabilità</translation>
    </message>
    <message>
      <source>lod,level of detection,threshold,noise,stable areas,uncertainty,registration</source>
      <translation>lod,livello di rilevabilità,soglia,rumore,aree stabili,incertezza,registrazione</translation>
    </message>
    <message>
      <source>Cloud with stable and significant flags</source>
      <translation>Nuvola con gli indicatori stabile e significativo</translation>
    </message>
    <message>
      <source>Stable points used</source>
      <translation>Punti stabili usati</translation>
    </message>
    <message>
      <source>Mean stable distance (m)</source>
      <translation>Distanza media sulle aree stabili (m)</translation>
    </message>
    <message>
      <source>Standard deviation of the stable distances (m)</source>
      <translation>Deviazione standard delle distanze stabili (m)</translation>
    </message>
    <message>
      <source>RMSE of the stable distances (m)</source>
      <translation>RMSE delle distanze stabili (m)</translation>
    </message>
    <message>
      <source>Morphometry</source>
      <translation>Morfometria</translation>
    </message>
    <message>
      <source>point cloud,lidar,normals,azimuth,dip direction,slope,roughness,density,svd,cliff</source>
      <translation>nuvola di punti,lidar,normali,azimut,direzione di immersione,pendenza,rugosità,densità,svd,parete</translation>
    </message>
    <message>
      <source>Point cloud (reference survey)</source>
      <translation>Nuvola di punti (rilievo di riferimento)</translation>
    </message>
    <message>
      <source>Points</source>
      <translation>Punti</translation>
    </message>
    <message>
      <source>Points with too few neighbours</source>
      <translation>Punti con troppo pochi vicini</translation>
    </message>
    <message>
      <source>Normal Distance</source>
      <translation>Distanza normale</translation>
    </message>
    <message>
      <source>point cloud,change detection,m3c2,distance,normal,prism,lidar,landslide,rockfall</source>
      <translation>nuvola di punti,rilevamento delle variazioni,m3c2,distanza,normale,prisma,lidar,frana,crollo</translation>
    </message>
    <message>
      <source>Reference cloud (e.g. first survey)</source>
      <translation>Nuvola di riferimento (ad es. primo rilievo)</translation>
    </message>
    <message>
      <source>Compared cloud (e.g. later survey)</source>
      <translation>Nuvola confrontata (ad es. rilievo successivo)</translation>
    </message>
    <message>
      <source>Normal distances</source>
      <translation>Distanze normali</translation>
    </message>
    <message>
      <source>Reference points</source>
      <translation>Punti di riferimento</translation>
    </message>
    <message>
      <source>Points with an empty prism</source>
      <translation>Punti con prisma vuoto</translation>
    </message>
    <message>
      <source>Points with |d| &gt; lod95</source>
      <translation>Punti con |d| &gt; lod95</translation>
    </message>
    <message>
      <source>Points with |d| &gt; lod95_m3c2 (M3C2)</source>
      <translation>Punti con |d| &gt; lod95_m3c2 (M3C2)</translation>
    </message>
    <message>
      <source>Median distance</source>
      <translation>Distanza mediana</translation>
    </message>
    <message>
      <source>Median distance {:.3f} m; {:,} points significant (|distance| &gt; lod95, its 95 % uncertainty: {:.1%}; on unchanged ground under white noise 4.8–5.0 %) and {:,} beyond M3C2's mean-to-mean lod95_m3c2 ({:.1%}; for comparisons only: on the same unchanged ground it flags 61.7–89.1 %)</source>
      <translation>Distanza mediana {:.3f} m; {:,} punti significativi (|distanza| &gt; lod95, la sua incertezza al 95 %: {:.1%}; su terreno invariato con rumore bianco 4,8–5,0 %) e {:,} oltre lod95_m3c2, la soglia media-media di M3C2 ({:.1%}; solo per confronto: sullo stesso terreno invariato ne segnala il 61,7–89,1 %)</translation>
    </message>
    <message>
      <source>{:,} of {:,} reference points found no compared point in their prism: their distance is no-data (a gap, an occlusion, or change beyond ±Za/2).</source>
      <translation>{:,} di {:,} punti di riferimento non hanno trovato punti confrontati nel loro prisma: la loro distanza è nulla (no-data: una lacuna, un'occlusione o una variazione oltre ±Za/2).</translation>
    </message>
    <message>
      <source>Co-registration on Stable Areas</source>
      <translation>Coregistrazione sulle aree stabili</translation>
    </message>
    <message>
      <source>registration,icp,alignment,co-registration,stable areas,point cloud,lidar,transform</source>
      <translation>registration,icp,alignment,co-registration,stable areas,point cloud,lidar,transform,registrazione,allineamento,coregistrazione,aree stabili,nuvola di punti,trasformazione</translation>
    </message>
    <message>
      <source>Reference cloud (stays in place)</source>
      <translation>Nuvola di riferimento (resta ferma)</translation>
    </message>
    <message>
      <source>Compared cloud (the survey to move)</source>
      <translation>Nuvola confrontata (il rilievo da spostare)</translation>
    </message>
    <message>
      <source>Stable areas (polygons; empty: the whole overlap, robustly)</source>
      <translation>Aree stabili (poligoni; vuoto: tutta la sovrapposizione, in modo robusto)</translation>
    </message>
    <message>
      <source>Registered (moved) compared cloud</source>
      <translation>Nuvola confrontata registrata (spostata)</translation>
    </message>
    <message>
      <source>Transformation (4×4 text, CloudCompare's layout)</source>
      <translation>Trasformazione (testo 4×4, nel formato di CloudCompare)</translation>
    </message>
    <message>
      <source>RMS of the stable residuals before (m)</source>
      <translation>RMS dei residui stabili prima (m)</translation>
    </message>
    <message>
      <source>RMS of the stable residuals after (m)</source>
      <translation>RMS dei residui stabili dopo (m)</translation>
    </message>
    <message>
      <source>Registration error (m), for Normal Distance's REGISTRATION_ERROR</source>
      <translation>Errore di registrazione (m), per REGISTRATION_ERROR di Normal Distance</translation>
    </message>
    <message>
      <source>Iterations</source>
      <translation>Iterazioni</translation>
    </message>
    <message>
      <source>Points that drove the fit</source>
      <translation>Punti che hanno guidato l'adattamento</translation>
    </message>
    <message>
      <source>File of the registered cloud (for models)</source>
      <translation>File della nuvola registrata (per i modelli)</translation>
    </message>
    <message>
      <source>Text files (*.txt)</source>
      <translation>File di testo (*.txt)</translation>
    </message>
    <message>
      <source>Preparation</source>
      <translation>Preparazione</translation>
    </message>
    <message>
      <source>Change</source>
      <translation>Cambiamento</translation>
    </message>
    <message>
      <source>Time series</source>
      <translation>Serie temporali</translation>
    </message>
    <message>
      <source>Cancelled: no output was written.</source>
      <translation>Annullato: nessun output è stato scritto.</translation>
    </message>
    <message>
      <source>Not enough memory for this cloud. Close other programs, or split the cloud into tiles and run the tiles one by one.</source>
      <translation>Memoria insufficiente per questa nuvola. Chiudete altri programmi, oppure dividete la nuvola in tasselli ed elaborateli uno alla volta.</translation>
    </message>
    <message>
      <source>Unexpected error in {} ({}: {}). Check the inputs and parameters; if they look right, please report it with the log of a run with --verbose (in QGIS: the Log Messages panel).</source>
      <translation>Errore inatteso in {} ({}: {}). Controllate i dati e i parametri; se sono corretti, segnalate l'errore allegando il log di un'esecuzione con --verbose (in QGIS: il pannello Messaggi di log).</translation>
    </message>
    <message>
      <source>Two outputs have the same file name: give each output its own file.</source>
      <translation>Due output hanno lo stesso nome di file: date a ciascun output un file proprio.</translation>
    </message>
    <message>
      <source>greater than 0</source>
      <translation>maggiore di 0</translation>
    </message>
    <message>
      <source>a finite number</source>
      <translation>un numero finito</translation>
    </message>
    <message>
      <source>is out of range</source>
      <translation>è fuori dall'intervallo ammesso</translation>
    </message>
    <message>
      <source>is not a finite number</source>
      <translation>non è un numero finito</translation>
    </message>
    <message>
      <source>Incorrect parameter value for {}: {}</source>
      <translation>Valore del parametro non corretto per {}: {}</translation>
    </message>
    <message>
      <source>{} is required: give it a value.</source>
      <translation>{} è obbligatorio: indicate un valore.</translation>
    </message>
    <message>
      <source> and </source>
      <translation> e </translation>
    </message>
    <message>
      <source>{}: {} {}; it must be {}.</source>
      <translation>{}: {} {}; deve essere {}.</translation>
    </message>
    <message>
      <source>{} is a folder; give a point cloud file (for an EPT, its ept.json).</source>
      <translation>{} è una cartella; indicate un file di nuvola di punti (per un EPT, il suo ept.json).</translation>
    </message>
    <message>
      <source>The point cloud file {} does not exist. Check the path and the name.</source>
      <translation>Il file di nuvola di punti {} non esiste. Controllate il percorso e il nome.</translation>
    </message>
    <message>
      <source>{} is neither a point cloud file nor a layer of the project. Check the name.</source>
      <translation>{} non è né un file di nuvola di punti né un layer del progetto. Controllate il nome.</translation>
    </message>
    <message>
      <source>The output {} ({}) is a folder: give a file name in that folder.</source>
      <translation>L'output {} ({}) è una cartella: indicate un nome di file in quella cartella.</translation>
    </message>
    <message>
      <source>The output folder {} does not exist. Create it first.</source>
      <translation>La cartella di output {} non esiste. Createla prima.</translation>
    </message>
    <message>
      <source>The output folder {} is read-only: choose another one.</source>
      <translation>La cartella di output {} è di sola lettura: sceglietene un'altra.</translation>
    </message>
    <message>
      <source>at least {}</source>
      <translation>almeno {}</translation>
    </message>
    <message>
      <source>at most {}</source>
      <translation>al massimo {}</translation>
    </message>
    <message>
      <source>{}: '{}' is not a number.</source>
      <translation>{}: '{}' non è un numero.</translation>
    </message>
    <message>
      <source>The report {} must be an .html file.</source>
      <translation>Il rapporto {} deve essere un file .html.</translation>
    </message>
    <message>
      <source>a whole number {}</source>
      <translation>un numero intero {}</translation>
    </message>
    <message>
      <source>{}: '{}' is not a coordinate reference system QGIS knows. Give it as EPSG:code (e.g. EPSG:32633) or as WKT.</source>
      <translation>{}: '{}' non è un sistema di riferimento noto a QGIS. Indicatelo come EPSG:codice (ad es. EPSG:32633) o come WKT.</translation>
    </message>
    <message>
      <source>Coordinate reference system (overrides the one in the file)</source>
      <translation>Sistema di riferimento delle coordinate (sostituisce quello del file)</translation>
    </message>
    <message>
      <source>{} report</source>
      <translation>Rapporto {}</translation>
    </message>
    <message>
      <source>{report}, {date}</source>
      <translation>{report}, {date}</translation>
    </message>
    <message>
      <source>HTML files (*.html)</source>
      <translation>File HTML (*.html)</translation>
    </message>
    <message>
      <source>The output {} would write over the input {}. Choose another file name for {}.</source>
      <translation>L'output {} sovrascriverebbe il dato in ingresso {}. Scegliete un altro nome di file per {}.</translation>
    </message>
    <message>
      <source>{}: {}. Check that the file or folder exists and that you may write there.</source>
      <translation>{}: {}. Controllate che il file o la cartella esista e che abbiate i permessi di scrittura.</translation>
    </message>
    <message>
      <source>Could not write {}: the disk is full or the file may not grow larger ({}). Free some space or choose another folder; no output was written.</source>
      <translation>Impossibile scrivere {}: il disco è pieno o il file non può crescere oltre ({}). Liberate spazio o scegliete un'altra cartella; nessun output è stato scritto.</translation>
    </message>
    <message>
      <source>Could not write {}: the disk may be full, or the file not allowed to grow. Free some space or choose another folder; no output was written.</source>
      <translation>Impossibile scrivere {}: il disco potrebbe essere pieno, o il file non può crescere. Liberate spazio o scegliete un'altra cartella; nessun output è stato scritto.</translation>
    </message>
    <message>
      <source>stable areas</source>
      <translation>aree stabili</translation>
    </message>
    <message>
      <source>The stable-area layer has no feature: draw at least one polygon.</source>
      <translation>Il layer delle aree stabili non ha elementi: disegnate almeno un poligono.</translation>
    </message>
    <message>
      <source>The stable-area layer has no polygon: draw at least one.</source>
      <translation>Il layer delle aree stabili non ha poligoni: disegnatene almeno uno.</translation>
    </message>
    <message>
      <source>exclusion areas</source>
      <translation>aree di esclusione</translation>
    </message>
    <message>
      <source>The exclusion-area layer has no polygon: no point is excluded.</source>
      <translation>Il layer delle aree di esclusione non ha poligoni: nessun punto è escluso.</translation>
    </message>
    <message>
      <source>The cloud has no CRS: the polygons are used in their own CRS.</source>
      <translation>La nuvola non ha un SR: i poligoni sono usati nel loro SR.</translation>
    </message>
    <message>
      <source>The {role} must be polygons, but the layer holds {holds}. Draw the {role} as polygons.</source>
      <translation>Le {role} devono essere poligoni, ma il layer contiene {holds}. Disegnate le {role} come poligoni.</translation>
    </message>
    <message>
      <source>The {role} polygon {name} crosses itself: it is repaired (as QGIS's Fix geometries does), and the points inside the repaired polygon are used. Check it and correct it if the repair is not what you meant.</source>
      <translation>Il poligono {name} delle {role} interseca se stesso: viene riparato (come fa Correggi geometrie di QGIS) e si usano i punti dentro il poligono riparato. Controllatelo e correggetelo se la riparazione non è ciò che intendevate.</translation>
    </message>
    <message>
      <source>QGIS gave no reason</source>
      <translation>QGIS non ha indicato il motivo</translation>
    </message>
    <message>
      <source>Could not write {path}: {reason}. Choose another file name or format; no output was written.</source>
      <translation>Impossibile scrivere {path}: {reason}. Scegliete un altro nome di file o un altro formato; nessun output è stato scritto.</translation>
    </message>
    <message>
      <source>Neighbourhood cube half-side R (m)</source>
      <translation>Semilato R del cubo di vicinato (m)</translation>
    </message>
    <message>
      <source>Minimum number of neighbours N_min</source>
      <translation>Numero minimo di vicini N_min</translation>
    </message>
    <message>
      <source>Orientation of the normals</source>
      <translation>Orientazione delle normali</translation>
    </message>
    <message>
      <source>Prism base half-side r (m)</source>
      <translation>Semilato r della base del prisma (m)</translation>
    </message>
    <message>
      <source>Prism length Za (m; change up to ±Za/2 is found)</source>
      <translation>Lunghezza Za del prisma (m; si rilevano variazioni fino a ±Za/2)</translation>
    </message>
    <message>
      <source>Averaging cube half-side Ra (m; 0 = no averaging)</source>
      <translation>Semilato Ra del cubo di media (m; 0 = nessuna media)</translation>
    </message>
    <message>
      <source>Direction of measurement</source>
      <translation>Direzione di misura</translation>
    </message>
    <message>
      <source>Registration error (m)</source>
      <translation>Errore di registrazione (m)</translation>
    </message>
    <message>
      <source>Stable areas (polygons)</source>
      <translation>Aree stabili (poligoni)</translation>
    </message>
    <message>
      <source>Level of detection</source>
      <translation>Livello di rilevabilità</translation>
    </message>
    <message>
      <source>User level of detection (m)</source>
      <translation>Livello di rilevabilità dell'utente (m)</translation>
    </message>
    <message>
      <source>Clustering</source>
      <translation>Raggruppamento</translation>
    </message>
    <message>
      <source>Multiplication factor F</source>
      <translation>Fattore moltiplicativo F</translation>
    </message>
    <message>
      <source>DBSCAN: minimum neighbours of a core point</source>
      <translation>DBSCAN: numero minimo di vicini di un punto centrale</translation>
    </message>
    <message>
      <source>Minimum points per zone</source>
      <translation>Numero minimo di punti per zona</translation>
    </message>
    <message>
      <source>Zone outline</source>
      <translation>Contorno della zona</translation>
    </message>
    <message>
      <source>Concave hull ratio (0 = tightest, 1 = convex)</source>
      <translation>Rapporto dell'inviluppo concavo (0 = più aderente, 1 = convesso)</translation>
    </message>
    <message>
      <source>Memory limit (GB; larger surveys are processed tile by tile)</source>
      <translation>Limite di memoria (GB; i rilievi più grandi sono elaborati a tasselli)</translation>
    </message>
    <message>
      <source>Dask scheduler (e.g. tcp://10.0.0.5:8786; empty: this computer)</source>
      <translation>Scheduler Dask (es. tcp://10.0.0.5:8786; vuoto: questo computer)</translation>
    </message>
    <message>
      <source>Motion</source>
      <translation>Movimento</translation>
    </message>
    <message>
      <source>Directions of the motion the stable areas do not determine</source>
      <translation>Direzioni del moto che le aree stabili non determinano</translation>
    </message>
    <message>
      <source>Registration method</source>
      <translation>Metodo di registrazione</translation>
    </message>
    <message>
      <source>Largest correspondence distance (m)</source>
      <translation>Distanza massima di corrispondenza (m)</translation>
    </message>
    <message>
      <source>Largest number of iterations</source>
      <translation>Numero massimo di iterazioni</translation>
    </message>
    <message>
      <source>Convergence: stop when the last step moved no point more than (m)</source>
      <translation>Convergenza: fermarsi quando l'ultimo passo non ha spostato alcun punto più di (m)</translation>
    </message>
    <message>
      <source>Returns kept</source>
      <translation>Ritorni conservati</translation>
    </message>
    <message>
      <source>Isolated points: radius (m)</source>
      <translation>Punti isolati: raggio (m)</translation>
    </message>
    <message>
      <source>Exclusion areas (polygons, e.g. vegetation drawn by hand)</source>
      <translation>Aree di esclusione (poligoni, es. vegetazione disegnata a mano)</translation>
    </message>
    <message>
      <source>Ground filter: cell size (m; about the ground points' spacing)</source>
      <translation>Filtro del terreno: dimensione della cella (m; circa la spaziatura dei punti di terreno)</translation>
    </message>
    <message>
      <source>Ground filter: largest window (m; wider than the widest tree or bush)</source>
      <translation>Filtro del terreno: finestra massima (m; più larga dell'albero o del cespuglio più largo)</translation>
    </message>
    <message>
      <source>Ground filter: steepest slope of the terrain (degrees)</source>
      <translation>Filtro del terreno: pendenza massima del terreno (gradi)</translation>
    </message>
    <message>
      <source>Ground filter: height threshold above the ground surface (m)</source>
      <translation>Filtro del terreno: soglia di altezza sulla superficie del terreno (m)</translation>
    </message>
    <message>
      <source>Ground filter: threshold added per unit of surface slope (m)</source>
      <translation>Filtro del terreno: soglia aggiunta per unità di pendenza della superficie (m)</translation>
    </message>
    <message>
      <source>Upward</source>
      <translation>Verso l'alto</translation>
    </message>
    <message>
      <source>Towards the sensor position</source>
      <translation>Verso la posizione del sensore</translation>
    </message>
    <message>
      <source>Sensor position x, y, z (in the cloud's CRS; for 'towards the sensor')</source>
      <translation>Posizione del sensore x, y, z (nel SR della nuvola; per 'verso il sensore')</translation>
    </message>
    <message>
      <source>Local normal (thesis)</source>
      <translation>Normale locale (tesi)</translation>
    </message>
    <message>
      <source>Vertical (DEM of difference)</source>
      <translation>Verticale (DEM di differenza)</translation>
    </message>
    <message>
      <source>Standard deviation σ of the stable distances (thesis)</source>
      <translation>Deviazione standard σ delle distanze stabili (tesi)</translation>
    </message>
    <message>
      <source>1.96 σ (95 % confidence)</source>
      <translation>1,96 σ (confidenza 95 %)</translation>
    </message>
    <message>
      <source>95th percentile of |distance| on the stable areas</source>
      <translation>95° percentile di |distanza| sulle aree stabili</translation>
    </message>
    <message>
      <source>User value</source>
      <translation>Valore dell'utente</translation>
    </message>
    <message>
      <source>Subtract the mean stable distance (registration offset)</source>
      <translation>Sottrai la distanza media stabile (scostamento di registrazione)</translation>
    </message>
    <message>
      <source>Distance attribute (empty: avg_distance)</source>
      <translation>Attributo della distanza (vuoto: avg_distance)</translation>
    </message>
    <message>
      <source>Linkage: F × mean nearest-neighbour distance (thesis)</source>
      <translation>Concatenamento: F × distanza media dal vicino più prossimo (tesi)</translation>
    </message>
    <message>
      <source>DBSCAN: linkage plus a minimum number of neighbours (noisy slopes)</source>
      <translation>DBSCAN: concatenamento più un numero minimo di vicini (versanti rumorosi)</translation>
    </message>
    <message>
      <source>Convex hull (thesis)</source>
      <translation>Inviluppo convesso (tesi)</translation>
    </message>
    <message>
      <source>Concave hull</source>
      <translation>Inviluppo concavo</translation>
    </message>
    <message>
      <source>Each survey against the reference (thesis periods A, B, C…)</source>
      <translation>Ogni rilievo rispetto al riferimento (periodi A, B, C… della tesi)</translation>
    </message>
    <message>
      <source>Each survey against the one before</source>
      <translation>Ogni rilievo rispetto al precedente</translation>
    </message>
    <message>
      <source>One per period (from that period's stable distances)</source>
      <translation>Uno per periodo (dalle distanze stabili di quel periodo)</translation>
    </message>
    <message>
      <source>One for the whole series (all periods' stable distances pooled)</source>
      <translation>Uno per tutta la serie (distanze stabili di tutti i periodi riunite)</translation>
    </message>
    <message>
      <source>Register each later survey to the reference on the stable areas first (its registration error then replaces REGISTRATION_ERROR)</source>
      <translation>Registrare prima ogni rilievo successivo sul riferimento nelle aree stabili (il suo errore di registrazione sostituisce allora REGISTRATION_ERROR)</translation>
    </message>
    <message>
      <source>Pre-alarm rate (mm/h; empty: no alert levels)</source>
      <translation>Velocità di preallarme (mm/h; vuoto: nessun livello di allerta)</translation>
    </message>
    <message>
      <source>Alarm rate (mm/h)</source>
      <translation>Velocità di allarme (mm/h)</translation>
    </message>
    <message>
      <source>Rigid (rotation and translation, 6 DOF)</source>
      <translation>Rigido (rotazione e traslazione, 6 gradi di libertà)</translation>
    </message>
    <message>
      <source>Translation only</source>
      <translation>Solo traslazione</translation>
    </message>
    <message>
      <source>Leave them unmoved, with a warning</source>
      <translation>Lasciarle ferme, con un avviso</translation>
    </message>
    <message>
      <source>Refuse the registration</source>
      <translation>Rifiutare la registrazione</translation>
    </message>
    <message>
      <source>Point-to-plane ICP (default)</source>
      <translation>ICP punto-piano (predefinito)</translation>
    </message>
    <message>
      <source>Point-to-point ICP</source>
      <translation>ICP punto-punto</translation>
    </message>
    <message>
      <source>Cube half-side R of the reference's normals (m)</source>
      <translation>Semilato R del cubo per le normali del riferimento (m)</translation>
    </message>
    <message>
      <source>Initial transformation (4×4 text file, e.g. from CloudCompare, or its 16 numbers typed row by row)</source>
      <translation>Trasformazione iniziale (file di testo 4×4, es. da CloudCompare, o i suoi 16 numeri digitati riga per riga)</translation>
    </message>
    <message>
      <source>LAS classes kept, e.g. 2 or 2, 3 (empty: every class)</source>
      <translation>Classi LAS conservate, es. 2 oppure 2, 3 (vuoto: tutte le classi)</translation>
    </message>
    <message>
      <source>All</source>
      <translation>Tutti</translation>
    </message>
    <message>
      <source>First (return number 1)</source>
      <translation>Primo (numero di ritorno 1)</translation>
    </message>
    <message>
      <source>Last (return number = number of returns)</source>
      <translation>Ultimo (numero di ritorno = numero di ritorni)</translation>
    </message>
    <message>
      <source>Single (one return)</source>
      <translation>Unico (un solo ritorno)</translation>
    </message>
    <message>
      <source>Statistical outlier removal: neighbours k (empty: off)</source>
      <translation>Rimozione statistica dei punti anomali: vicini k (vuoto: disattivata)</translation>
    </message>
    <message>
      <source>Isolated points: fewer neighbours than N within the radius (empty: off)</source>
      <translation>Punti isolati: meno di N vicini entro il raggio (vuoto: disattivato)</translation>
    </message>
    <message>
      <source>Statistical outlier removal: limit mean + n·σ, n</source>
      <translation>Rimozione statistica dei punti anomali: soglia media + n·σ, n</translation>
    </message>
    <message>
      <source>Scales: cube half-sides of the neighbourhoods (m, comma-separated)</source>
      <translation>Scale: semilati dei cubi degli intorni (m, separati da virgole)</translation>
    </message>
    <message>
      <source>Distance attribute</source>
      <translation>Attributo della distanza</translation>
    </message>
    <message>
      <source>Text files (*.txt *.mat *.csv);;All files (*)</source>
      <translation>File di testo (*.txt *.mat *.csv);;Tutti i file (*)</translation>
    </message>
    <message>
      <source>The scales '{}' are not numbers: give cube half-sides in metres separated by commas, for example 0.5, 1, 2.</source>
      <translation>Le scale '{}' non sono numeri: date semilati dei cubi in metri separati da virgole, per esempio 0.5, 1, 2.</translation>
    </message>
    <message>
      <source>Installing the Python packages of Slope Change</source>
      <translation>Installazione dei pacchetti Python di Slope Change</translation>
    </message>
    <message>
      <source>Slope Change</source>
      <translation>Slope Change</translation>
    </message>
    <message>
      <source>Install</source>
      <translation>Installa</translation>
    </message>
    <message>
      <source>The packages are installed: the algorithms run now.</source>
      <translation>I pacchetti sono installati: ora gli algoritmi funzionano.</translation>
    </message>
    <message>
      <source>needs the Python packages {}, which this QGIS cannot import.</source>
      <translation>richiede i pacchetti Python {}, che questo QGIS non riesce a importare.</translation>
    </message>
    <message>
      <source>The installation failed (see the Slope Change log). Install by hand with: {}</source>
      <translation>L'installazione non è riuscita (vedere il log di Slope Change). Installate a mano con: {}</translation>
    </message>
    <message>
      <source>Slope change</source>
      <translation>Variazioni dei versanti</translation>
    </message>
    <message>
      <source>Negative zones (detachment)</source>
      <translation>Zone negative (distacco)</translation>
    </message>
    <message>
      <source>Positive zones (bulge, deposit)</source>
      <translation>Zone positive (rigonfiamento, deposito)</translation>
    </message>
    <message>
      <source>Registration error given to Normal Distance (m; 0 without registration)</source>
      <translation>Errore di registrazione dato a Distanza normale (m; 0 senza registrazione)</translation>
    </message>
    <message>
      <source>Slope change workflow (model)</source>
      <translation>Flusso di lavoro Slope Change (modello)</translation>
    </message>
    <message>
      <source>Slope change {}</source>
      <translation>Variazioni dei versanti {}</translation>
    </message>
    <message>
      <source>Dask scheduler address for large surveys (empty: this computer)</source>
      <translation>Indirizzo dello scheduler Dask per rilievi grandi (vuoto: questo computer)</translation>
    </message>
    <message>
      <source>a CRS without a name</source>
      <translation>un SR senza nome</translation>
    </message>
    <message>
      <source>cluster_zones needs the level of detection: give lod in metres, or the result of level_of_detection.</source>
      <translation>cluster_zones ha bisogno del livello di rilevabilità: indicare lod in metri, oppure il risultato di level_of_detection.</translation>
    </message>
    <message>
      <source>The classifier file</source>
      <translation>Il file del classificatore</translation>
    </message>
    <message>
      <source>The training examples hold {ground:,} ground or rock points and {vegetation:,} vegetation points: each class needs at least {needed} examples. Add examples of the missing class (polygons over it, or points classified 2 for ground and 3 to 5 for vegetation).</source>
      <translation>Gli esempi di addestramento contengono {ground:,} punti di terreno o roccia e {vegetation:,} punti di vegetazione: ogni classe richiede almeno {needed} esempi. Aggiungete esempi della classe mancante (poligoni sopra di essa, o punti classificati 2 per il terreno e da 3 a 5 per la vegetazione).</translation>
    </message>
    <message>
      <source>{source} is not a vegetation classifier saved by Slope Change, or it is damaged: train the classifier again, or choose the file it saved.</source>
      <translation>{source} non è un classificatore della vegetazione salvato da Slope Change, oppure è danneggiato: addestrate di nuovo il classificatore, o scegliete il file che ha salvato.</translation>
    </message>
    <message>
      <source>{source} was saved by another version of Slope Change (classifier format {found}, this version reads {expected}): train the classifier again with this version.</source>
      <translation>{source} è stato salvato da un'altra versione di Slope Change (formato del classificatore {found}, questa versione legge {expected}): addestrate di nuovo il classificatore con questa versione.</translation>
    </message>
    <message>
      <source>{source} is damaged (some of its numbers are missing or unreadable): train the classifier again.</source>
      <translation>{source} è danneggiato (alcuni suoi numeri mancano o sono illeggibili): addestrate di nuovo il classificatore.</translation>
    </message>
    <message>
      <source>k of outlier removal</source>
      <translation>k della rimozione dei punti anomali</translation>
    </message>
    <message>
      <source>N of isolated points</source>
      <translation>N dei punti isolati</translation>
    </message>
    <message>
      <source>Keeping chosen classes needs the classification of the points.</source>
      <translation>Per conservare le classi scelte serve la classificazione dei punti.</translation>
    </message>
    <message>
      <source>Keeping chosen returns needs the return numbers of the points.</source>
      <translation>Per conservare i ritorni scelti servono i numeri di ritorno dei punti.</translation>
    </message>
    <message>
      <source>The standard deviation multiplier n must be a number ≥ 0.</source>
      <translation>Il moltiplicatore n della deviazione standard deve essere un numero ≥ 0.</translation>
    </message>
    <message>
      <source>The radius of isolated points must be a positive number of metres.</source>
      <translation>Il raggio dei punti isolati deve essere un numero positivo di metri.</translation>
    </message>
    <message>
      <source>Statistical outlier removal with k = {k} needs more than {k} points; {count} are left.</source>
      <translation>La rimozione statistica dei punti anomali con k = {k} richiede più di {k} punti; ne restano {count}.</translation>
    </message>
    <message>
      <source>The number of neighbours {what} must be a positive whole number (got {value}).</source>
      <translation>Il numero di vicini {what} deve essere un numero intero positivo (indicato: {value}).</translation>
    </message>
    <message>
      <source>link distance</source>
      <translation>distanza di collegamento</translation>
    </message>
    <message>
      <source>DBSCAN radius (eps)</source>
      <translation>raggio DBSCAN (eps)</translation>
    </message>
    <message>
      <source>DBSCAN needs at least 1 neighbour for a core point.</source>
      <translation>DBSCAN richiede almeno 1 vicino per un punto centrale.</translation>
    </message>
    <message>
      <source>The link distance is too small for the extent of the points.</source>
      <translation>La distanza di collegamento è troppo piccola per l'estensione dei punti.</translation>
    </message>
    <message>
      <source>The {name} must be a positive number of metres (got {value}).</source>
      <translation>Il valore «{name}» deve essere un numero positivo di metri (indicato: {value}).</translation>
    </message>
    <message>
      <source>With a {what} of {size:g} m each point has about {neighbours:,.0f} neighbours: the search would visit about {pairs:.1e} pairs of points and run for a very long time. Choose a smaller {what} (10 to a few hundred neighbours is usual; the thesis used 0.5–1 m on TLS and UAV clouds).</source>
      <translation>Con {what} di {size:g} m ogni punto ha circa {neighbours:,.0f} vicini: la ricerca visiterebbe circa {pairs:.1e} coppie di punti e durerebbe moltissimo. Scegliete un valore più piccolo per {what} (di solito da 10 a qualche centinaio di vicini; la tesi ha usato 0,5–1 m su nuvole TLS e da drone).</translation>
    </message>
    <message>
      <source>With a prism size of r = {base:g} m and Za = {length:g} m the search of each of the {count:,} points visits about {visits:,.0f} points and cell columns: about {total:.1e} in all, a very long run. Choose a smaller prism base half-side r or length Za (r of a few point spacings, Za a little more than twice the largest change; the thesis used r = 0.5 m and Za = 5 m on TLS and UAV clouds).</source>
      <translation>Con un prisma di r = {base:g} m e Za = {length:g} m la ricerca di ciascuno dei {count:,} punti visita circa {visits:,.0f} punti e colonne di celle: circa {total:.1e} in tutto, un'elaborazione lunghissima. Scegliete un semilato r della base o una lunghezza Za del prisma più piccoli (r di qualche spaziatura fra i punti, Za poco più del doppio della variazione massima; la tesi ha usato r = 0,5 m e Za = 5 m su nuvole TLS e da drone).</translation>
    </message>
    <message>
      <source>First run of this version of Slope Change on this computer: its computation kernels are compiled for this machine as each step first needs them (20 s to a minute, once); later runs start at once.</source>
      <translation>Prima esecuzione di questa versione di Slope Change su questo computer: i suoi nuclei di calcolo vengono compilati per questa macchina man mano che ogni passo ne ha bisogno (da 20 s a un minuto, una sola volta); le esecuzioni successive partono subito.</translation>
    </message>
    <message>
      <source>neighbourhood cube half-side R</source>
      <translation>il semilato R del cubo di vicinato</translation>
    </message>
    <message>
      <source>The cube half-side must be positive.</source>
      <translation>Il semilato del cubo deve essere positivo.</translation>
    </message>
    <message>
      <source>vertical</source>
      <translation>verticale</translation>
    </message>
    <message>
      <source>horizontal</source>
      <translation>orizzontale</translation>
    </message>
    <message>
      <source>plunging {plunge:.0f}° towards azimuth {azimuth:.0f}°</source>
      <translation>inclinato di {plunge:.0f}° verso l'azimut {azimuth:.0f}°</translation>
    </message>
    <message>
      <source>dipping {dip:.0f}° towards azimuth {azimuth:.0f}°</source>
      <translation>inclinato di {dip:.0f}° verso l'azimut {azimuth:.0f}°</translation>
    </message>
    <message>
      <source>horizontal at azimuth {azimuth:.0f}°</source>
      <translation>orizzontale all'azimut {azimuth:.0f}°</translation>
    </message>
    <message>
      <source>shift along a line {orientation}</source>
      <translation>traslazione lungo una retta {orientation}</translation>
    </message>
    <message>
      <source>shift within a plane {plane}</source>
      <translation>traslazione entro un piano {plane}</translation>
    </message>
    <message>
      <source>any shift</source>
      <translation>qualsiasi traslazione</translation>
    </message>
    <message>
      <source>rotation about an axis {orientation}</source>
      <translation>rotazione attorno a un asse {orientation}</translation>
    </message>
    <message>
      <source>rotation about any axis in a plane {plane}</source>
      <translation>rotazione attorno a qualsiasi asse in un piano {plane}</translation>
    </message>
    <message>
      <source>any rotation</source>
      <translation>qualsiasi rotazione</translation>
    </message>
    <message>
      <source>The number of neighbours must be at least 1.</source>
      <translation>Il numero di vicini deve essere almeno 1.</translation>
    </message>
    <message>
      <source>averaging cube half-side Ra</source>
      <translation>il semilato Ra del cubo di media</translation>
    </message>
    <message>
      <source>The prism base half-side and length must be positive.</source>
      <translation>Il semilato della base e la lunghezza del prisma devono essere positivi.</translation>
    </message>
    <message>
      <source>There must be one normal (x, y, z) per reference point.</source>
      <translation>Serve una normale (x, y, z) per ogni punto di riferimento.</translation>
    </message>
    <message>
      <source>inside the stable areas</source>
      <translation>nelle aree stabili</translation>
    </message>
    <message>
      <source>in the compared survey</source>
      <translation>nel rilievo confrontato</translation>
    </message>
    <message>
      <source>The largest correspondence distance must be a number.</source>
      <translation>La distanza massima di corrispondenza deve essere un numero.</translation>
    </message>
    <message>
      <source>The largest correspondence distance must be positive (m).</source>
      <translation>La distanza massima di corrispondenza deve essere positiva (m).</translation>
    </message>
    <message>
      <source>At least one iteration is needed.</source>
      <translation>Serve almeno un'iterazione.</translation>
    </message>
    <message>
      <source>The convergence distance must be positive (m).</source>
      <translation>La distanza di convergenza deve essere positiva (m).</translation>
    </message>
    <message>
      <source>The trimmed fraction must be between 0 and 0.5.</source>
      <translation>La frazione scartata deve essere compresa fra 0 e 0,5.</translation>
    </message>
    <message>
      <source>Point-to-plane ICP needs the normals of the reference.</source>
      <translation>L'ICP punto-piano richiede le normali del riferimento.</translation>
    </message>
    <message>
      <source>The initial transformation must be a 4×4 matrix of numbers.</source>
      <translation>La trasformazione iniziale deve essere una matrice 4×4 di numeri.</translation>
    </message>
    <message>
      <source>The last row of the initial transformation must be 0 0 0 1.</source>
      <translation>L'ultima riga della trasformazione iniziale deve essere 0 0 0 1.</translation>
    </message>
    <message>
      <source>The registration did not converge in {steps} iterations: the last step still moved points by {largest:.2g} m (convergence {convergence:g} m), with an RMS of {rms:.4g} m. Allow more iterations, a larger convergence distance, or give a coarse initial transformation.</source>
      <translation>La registrazione non è arrivata a convergenza in {steps} iterazioni: l'ultimo passo ha ancora spostato punti di {largest:.2g} m (convergenza {convergence:g} m), con un RMS di {rms:.4g} m. Consentite più iterazioni o una distanza di convergenza maggiore, oppure indicate una trasformazione iniziale approssimata.</translation>
    </message>
    <message>
      <source>The stable areas do not determine the motion fully: {directions}. Add stable areas that face other directions (ground sloping another way, a rock face across the first one), or choose to leave these directions unmoved.</source>
      <translation>Le aree stabili non determinano del tutto il moto: {directions}. Aggiungete aree stabili rivolte in altre direzioni (terreno inclinato in un altro verso, una parete di roccia di traverso alla prima), oppure scegliete di lasciare ferme queste direzioni.</translation>
    </message>
    <message>
      <source>Only {count} compared points lie {where}; the registration needs at least {needed}. Draw larger or more stable areas.</source>
      <translation>Solo {count} punti confrontati si trovano {where}; la registrazione ne richiede almeno {needed}. Disegnate aree stabili più grandi o più numerose.</translation>
    </message>
    <message>
      <source>Only {count} compared points {where} have a reference point with a normal within {distance:g} m; {missing:,} more are paired with reference points that have no normal: the normals' cube holds too few reference points at their spacing of about {spacing:.2g} m. Give a larger cube half-side R (about {suggested:g} m here) and run again.</source>
      <translation>Solo {count} punti confrontati {where} hanno un punto di riferimento con una normale entro {distance:g} m; altri {missing:,} sono accoppiati a punti di riferimento senza normale: il cubo delle normali contiene troppo pochi punti di riferimento alla loro spaziatura di circa {spacing:.2g} m. Indicate un semilato del cubo R maggiore (qui circa {suggested:g} m) e rieseguite.</translation>
    </message>
    <message>
      <source>Only {count} compared points {where} have a reference point within {distance:g} m; the registration needs at least {needed}. Check that the surveys overlap, give a coarse initial transformation or a larger correspondence distance.</source>
      <translation>Solo {count} punti confrontati {where} hanno un punto di riferimento entro {distance:g} m; la registrazione ne richiede almeno {needed}. Controllate che i rilievi si sovrappongano, indicate una trasformazione iniziale approssimata o una distanza di corrispondenza maggiore.</translation>
    </message>
    <message>
      <source>The scales must be positive cube half-sides in metres (for example 0.5, 1, 2); got {scales}.</source>
      <translation>Le scale devono essere semilati positivi dei cubi in metri (per esempio 0.5, 1, 2); ricevuto {scales}.</translation>
    </message>
    <message>
      <source>none</source>
      <translation>nessuno</translation>
    </message>
    <message>
      <source>ordinary</source>
      <translation>ordinario</translation>
    </message>
    <message>
      <source>alarm</source>
      <translation>allarme</translation>
    </message>
    <message>
      <source>pre-alarm</source>
      <translation>preallarme</translation>
    </message>
    <message>
      <source>Two epochs have the same survey date ({date}): a rate needs time between them. Check the dates (DATES parameter or file headers).</source>
      <translation>Due epoche hanno la stessa data di rilievo ({date}): una velocità richiede del tempo fra l'una e l'altra. Controllate le date (parametro DATES o intestazioni dei file).</translation>
    </message>
    <message>
      <source>The 'user' Level of Detection method needs a positive value (in metres).</source>
      <translation>Il metodo 'user' del livello di rilevabilità richiede un valore positivo (in metri).</translation>
    </message>
    <message>
      <source>No valid distance on the stable areas: check that the polygons cover compared points with a distance value.</source>
      <translation>Nessuna distanza valida sulle aree stabili: controllate che i poligoni coprano punti confrontati con un valore di distanza.</translation>
    </message>
    <message>
      <source>The standard deviation needs at least 2 valid distances on the stable areas.</source>
      <translation>La deviazione standard richiede almeno 2 distanze valide sulle aree stabili.</translation>
    </message>
    <message>
      <source>The memory limit of {limit:.3g} GB is too small: one tile with its halo of {halo:g} units holds about {points:,.0f} points and needs at least {needed:g} GB. Raise the memory limit to at least that, or use a smaller neighbourhood.</source>
      <translation>Il limite di memoria di {limit:.3g} GB è troppo basso: un tassello con il suo bordo di {halo:g} unità contiene circa {points:,.0f} punti e richiede almeno {needed:g} GB. Portate il limite di memoria almeno a questo valore, oppure usate un vicinato più piccolo.</translation>
    </message>
    <message>
      <source>collinear or coincident points</source>
      <translation>punti allineati o coincidenti</translation>
    </message>
    <message>
      <source>The Level of Detection must be a positive distance in metres (got {lod}).</source>
      <translation>Il livello di rilevabilità deve essere una distanza positiva in metri (indicato: {lod}).</translation>
    </message>
    <message>
      <source>The multiplication factor F of the mean point spacing must be positive (got {factor}).</source>
      <translation>Il fattore moltiplicativo F della spaziatura media fra i punti deve essere positivo (indicato: {factor}).</translation>
    </message>
    <message>
      <source>Every worker and the scheduler must be able to import Slope Change: start them with PYTHONPATH={path} (the plugin's folder and its parent, at the same paths or a copy of the same version) in a Python with laspy, lazrs, numba, scipy and dask (pip install laspy lazrs numba scipy dask distributed), then run again.</source>
      <translation>Ogni worker e lo scheduler devono poter importare Slope Change: avviateli con PYTHONPATH={path} (la cartella del plugin e la sua cartella superiore, agli stessi percorsi o una copia della stessa versione) in un Python con laspy, lazrs, numba, scipy e dask (pip install laspy lazrs numba scipy dask distributed), poi eseguite di nuovo.</translation>
    </message>
    <message>
      <source>The Dask scheduler at {address} does not answer ({error}). Start it with 'dask scheduler' and its workers with 'dask worker {address}', check the address and the firewall, or leave the Dask scheduler empty to compute in this process.</source>
      <translation>Lo scheduler Dask all'indirizzo {address} non risponde ({error}). Avviatelo con 'dask scheduler' e i suoi worker con 'dask worker {address}', controllate l'indirizzo e il firewall, oppure lasciate vuoto lo scheduler Dask per calcolare in questo processo.</translation>
    </message>
    <message>
      <source>The Dask cluster at {address} cannot run Slope Change's tasks ({error}). {install}</source>
      <translation>Il cluster Dask su {address} non può eseguire i compiti di Slope Change ({error}). {install}</translation>
    </message>
    <message>
      <source>The workers of the Dask cluster at {address} died while running a tile ({error}): they may lack memory (lower MEMORY_LIMIT), or cannot import Slope Change. {install}</source>
      <translation>I worker del cluster Dask su {address} si sono fermati durante un tassello ({error}): potrebbero non avere abbastanza memoria (riducete MEMORY_LIMIT) o non riuscire a importare Slope Change. {install}</translation>
    </message>
    <message>
      <source>The Dask scheduler address '{address}' is malformed: give it as tcp://host:port (e.g. tcp://192.168.1.20:8786), or leave it empty to compute in this process.</source>
      <translation>L'indirizzo dello scheduler Dask '{address}' non è valido: indicatelo come tcp://host:porta (ad es. tcp://192.168.1.20:8786), oppure lasciatelo vuoto per calcolare in questo processo.</translation>
    </message>
    <message>
      <source>The Dask cluster at {address} lost all its workers and none came back within {seconds:g} s. {install}</source>
      <translation>Il cluster Dask su {address} ha perso tutti i suoi worker e nessuno è tornato entro {seconds:g} s. {install}</translation>
    </message>
    <message>
      <source>The Dask scheduler at {address} has no worker ({error}). Start one with 'dask worker {address}' on a machine that can import Slope Change and read the input files at the same paths.</source>
      <translation>Lo scheduler Dask all'indirizzo {address} non ha worker ({error}). Avviatene uno con 'dask worker {address}' su una macchina che possa importare Slope Change e leggere i file in ingresso agli stessi percorsi.</translation>
    </message>
    <message>
      <source>no answer within {seconds:g} s</source>
      <translation>nessuna risposta entro {seconds:g} s</translation>
    </message>
    <message>
      <source>The output folder '{folder}' does not exist. Create it first.</source>
      <translation>La cartella di output '{folder}' non esiste. Createla prima.</translation>
    </message>
    <message>
      <source>A folder has the output's name</source>
      <translation>Una cartella ha il nome dell'output</translation>
    </message>
    <message>
      <source>A file or folder is in the way of an output</source>
      <translation>Un file o una cartella è d'intralcio a un output</translation>
    </message>
    <message>
      <source>Could not write {path} ({reason}): the disk is probably full, or the file is larger than this folder allows. Free some space or choose another folder.</source>
      <translation>Impossibile scrivere {path} ({reason}): probabilmente il disco è pieno, o il file è più grande di quanto questa cartella consenta. Liberate spazio o scegliete un'altra cartella.</translation>
    </message>
    <message>
      <source>'{path}' holds a JSON {kind}, not the JSON object of an EPT (ept.json) or a virtual point cloud (.vpc). Check that it is the right file.</source>
      <translation>'{path}' contiene un JSON {kind}, non l'oggetto JSON di un EPT (ept.json) o di una nuvola di punti virtuale (.vpc). Controllate che sia il file giusto.</translation>
    </message>
    <message>
      <source>'{path}' has no 'dataType': it is neither an Entwine Point Tile description (ept.json) nor a virtual point cloud (.vpc). Check that it is the right file.</source>
      <translation>'{path}' non ha 'dataType': non è né una descrizione Entwine Point Tile (ept.json) né una nuvola di punti virtuale (.vpc). Controllate che sia il file giusto.</translation>
    </message>
    <message>
      <source>'{path}' is an EPT with '{kind}' data; only LAZ data (dataType laszip) can be read. Convert it to COPC (e.g. with untwine or PDAL).</source>
      <translation>'{path}' è un EPT con dati '{kind}'; si possono leggere solo dati LAZ (dataType laszip). Convertitelo in COPC (ad es. con untwine o PDAL).</translation>
    </message>
    <message>
      <source>'{path}' has an 'srs' that is not a JSON object, as EPT needs.</source>
      <translation>'{path}' ha un 'srs' che non è un oggetto JSON, come richiede EPT.</translation>
    </message>
    <message>
      <source>'{path}' is not a virtual point cloud: it must be a GeoJSON FeatureCollection with a list of features (as written by PDAL's build_vpc or QGIS).</source>
      <translation>'{path}' non è una nuvola di punti virtuale: deve essere una FeatureCollection GeoJSON con un elenco di feature (come la scrivono build_vpc di PDAL o QGIS).</translation>
    </message>
    <message>
      <source>'{path}' lists the remote asset {href}: only local files next to the VPC or below its folder can be read (nothing is downloaded). Download the files, then build the VPC again from them.</source>
      <translation>'{path}' elenca la risorsa remota {href}: si possono leggere solo file locali accanto al VPC o sotto la sua cartella (non si scarica nulla). Scaricate i file, poi ricreate il VPC a partire da essi.</translation>
    </message>
    <message>
      <source>'{path}' lists the file {href}, outside the VPC's folder: an asset must be a path relative to the folder of the .vpc, in it or below it. Move the .vpc next to its files, or build it again there.</source>
      <translation>'{path}' elenca il file {href}, fuori dalla cartella del VPC: una risorsa deve essere un percorso relativo alla cartella del .vpc, in essa o sotto di essa. Spostate il .vpc accanto ai suoi file, o ricreatelo lì.</translation>
    </message>
    <message>
      <source>'{path}' lists no point data file.</source>
      <translation>'{path}' non elenca alcun file di dati di punti.</translation>
    </message>
    <message>
      <source>'{path}' is not a readable EPT or VPC description ({error}).</source>
      <translation>'{path}' non è una descrizione EPT o VPC leggibile ({error}).</translation>
    </message>
    <message>
      <source>Feature {number} of '{path}' is not a STAC item whose assets each have an 'href' (the path of its point cloud file). Build the VPC again.</source>
      <translation>La feature {number} di '{path}' non è un elemento STAC i cui asset abbiano ciascuno un 'href' (il percorso del suo file di nuvola di punti). Ricostruite il VPC.</translation>
    </message>
    <message>
      <source>'{name}' has an unknown point cloud extension. Use {formats} or {last}.</source>
      <translation>'{name}' ha un'estensione di nuvola di punti sconosciuta. Usate {formats} o {last}.</translation>
    </message>
    <message>
      <source>The point cloud file '{path}' does not exist. Check the path.</source>
      <translation>Il file di nuvola di punti '{path}' non esiste. Controllate il percorso.</translation>
    </message>
    <message>
      <source>The point cloud '{path}' contains no points.</source>
      <translation>La nuvola di punti '{path}' non contiene punti.</translation>
    </message>
    <message>
      <source>The output '{path}' is the input point cloud. Choose another output file; the input is never overwritten.</source>
      <translation>L'output '{path}' è la nuvola di punti in ingresso. Scegliete un altro file di output; il dato in ingresso non viene mai sovrascritto.</translation>
    </message>
    <message>
      <source>Writing '{name}' needs the LAZ compressor lazrs. Install it with: pip install lazrs</source>
      <translation>Per scrivere '{name}' serve il compressore LAZ lazrs. Installatelo con: pip install lazrs</translation>
    </message>
    <message>
      <source>Attribute '{name}' has {shape} values for {count} points.</source>
      <translation>L'attributo '{name}' ha {shape} valori per {count} punti.</translation>
    </message>
    <message>
      <source>The coordinates do not fit the LAS scale and offset of the input. Write the result as text (.txt) instead.</source>
      <translation>Le coordinate non rientrano nella scala e nell'offset LAS del dato in ingresso. Scrivete invece il risultato come testo (.txt).</translation>
    </message>
    <message>
      <source>The run metadata is larger than a LAS VLR can hold (64 KB).</source>
      <translation>I metadati dell'elaborazione superano la capacità di un VLR LAS (64 KB).</translation>
    </message>
    <message>
      <source>'{path}' announces {count} points but holds {found}. The file is probably truncated; copy or export it again.</source>
      <translation>'{path}' dichiara {count} punti ma ne contiene {found}. Probabilmente il file è troncato; copiatelo o esportatelo di nuovo.</translation>
    </message>
    <message>
      <source>Attribute '{name}' of type {dtype} cannot be stored in LAS.</source>
      <translation>L'attributo '{name}' di tipo {dtype} non può essere salvato in LAS.</translation>
    </message>
    <message>
      <source>Attribute name '{name}' is longer than the 32 bytes LAS allows.</source>
      <translation>Il nome dell'attributo '{name}' supera i 32 byte ammessi da LAS.</translation>
    </message>
    <message>
      <source>'{path}' is not a readable LAS/LAZ file ({error}). The file may be damaged or not a point cloud; try opening it in CloudCompare or re-exporting it.</source>
      <translation>'{path}' non è un file LAS/LAZ leggibile ({error}). Il file potrebbe essere danneggiato o non essere una nuvola di punti; provate ad aprirlo in CloudCompare o a esportarlo di nuovo.</translation>
    </message>
    <message>
      <source>'{path}' is compressed (LAZ), but no LAZ decompressor is installed. Install one with: pip install lazrs</source>
      <translation>'{path}' è compresso (LAZ), ma non è installato alcun decompressore LAZ. Installatene uno con: pip install lazrs</translation>
    </message>
    <message>
      <source>'{path}' is not a readable LAS/LAZ file ({error}).</source>
      <translation>'{path}' non è un file LAS/LAZ leggibile ({error}).</translation>
    </message>
    <message>
      <source>'{path}' could not be read completely ({error}). The file is probably truncated or damaged; copy or export it again.</source>
      <translation>Impossibile leggere completamente '{path}' ({error}). Probabilmente il file è troncato o danneggiato; copiatelo o esportatelo di nuovo.</translation>
    </message>
    <message>
      <source>'{path}' has a Slope Change metadata record that is not a JSON object (another program changed it): the record is ignored and the cloud is read as one without Slope Change metadata.</source>
      <translation>'{path}' ha un record di metadati di Slope Change che non è un oggetto JSON (un altro programma lo ha modificato): il record è ignorato e la nuvola è letta come una nuvola senza metadati di Slope Change.</translation>
    </message>
    <message>
      <source>The stable areas hold no polygon: give at least one.</source>
      <translation>Le aree stabili non contengono alcun poligono: indicarne almeno uno.</translation>
    </message>
    <message>
      <source>A stable-area geometry is not a GeoPackage geometry.</source>
      <translation>Una geometria delle aree stabili non è una geometria GeoPackage.</translation>
    </message>
    <message>
      <source>The stable areas must be polygons, but they hold {kind}. Draw them as polygons.</source>
      <translation>Le aree stabili devono essere poligoni, ma contengono {kind}. Disegnarle come poligoni.</translation>
    </message>
    <message>
      <source>'{path}' is not a readable GeoPackage ({error}).</source>
      <translation>'{path}' non è un GeoPackage leggibile ({error}).</translation>
    </message>
    <message>
      <source>The stable areas must be polygons: shapely geometries, GeoJSON or a GeoPackage (got {kind}).</source>
      <translation>Le aree stabili devono essere poligoni: geometrie shapely, GeoJSON o un GeoPackage (ricevuto {kind}).</translation>
    </message>
    <message>
      <source>The stable-area file '{path}' does not exist. Check the path.</source>
      <translation>Il file delle aree stabili '{path}' non esiste. Controllare il percorso.</translation>
    </message>
    <message>
      <source>'{path}' holds {count} feature layers ({names}): name the stable areas' layer with layer=.</source>
      <translation>'{path}' contiene {count} layer vettoriali ({names}): indicare il layer delle aree stabili con layer=.</translation>
    </message>
    <message>
      <source>'{path}' has no layer '{layer}'; its layers: {names}.</source>
      <translation>'{path}' non ha il layer '{layer}'; i suoi layer: {names}.</translation>
    </message>
    <message>
      <source>'{path}' is not a GeoJSON file ({error}). Give the stable areas as GeoJSON or GeoPackage polygons.</source>
      <translation>'{path}' non è un file GeoJSON ({error}). Fornire le aree stabili come poligoni GeoJSON o GeoPackage.</translation>
    </message>
    <message>
      <source>The folder '{folder}' for temporary tiles does not exist.</source>
      <translation>La cartella '{folder}' per i tasselli temporanei non esiste.</translation>
    </message>
    <message>
      <source>'{path}' does not hold at least three numeric columns x y z on every line. Save the points as text with one point per line: x y z [more columns].</source>
      <translation>'{path}' non contiene almeno tre colonne numeriche x y z su ogni riga. Salvate i punti come testo con un punto per riga: x y z [altre colonne].</translation>
    </message>
    <message>
      <source>'{path}' has points whose x, y or z is not a number (nan, inf or empty), the first on line {line}. Remove those lines and run again.</source>
      <translation>'{path}' ha punti la cui x, y o z non è un numero (nan, inf o vuoto), il primo alla riga {line}. Eliminate quelle righe ed eseguite di nuovo.</translation>
    </message>
    <message>
      <source>'{path}' holds points outside the bounds its header declares. The header is wrong; export the file again (e.g. with CloudCompare or PDAL).</source>
      <translation>'{path}' contiene punti fuori dai limiti dichiarati nella sua intestazione. L'intestazione è sbagliata; esportate di nuovo il file (ad es. con CloudCompare o PDAL).</translation>
    </message>
    <message>
      <source>'{path}' is not a readable COPC file ({error}).</source>
      <translation>'{path}' non è un file COPC leggibile ({error}).</translation>
    </message>
    <message>
      <source>'{path}' does not hold the same number of columns on every line. Save the points as text with one point per line.</source>
      <translation>'{path}' non ha lo stesso numero di colonne su ogni riga. Salvate i punti come testo con un punto per riga.</translation>
    </message>
    <message>
      <source>No tile holds any point: there is nothing to write.</source>
      <translation>Nessun tassello contiene punti: non c'è nulla da scrivere.</translation>
    </message>
    <message>
      <source>'{path}' has {count:,} points whose x, y or z is not a number (nan, inf or empty), the first on line {line}. Remove those lines and run again.</source>
      <translation>'{path}' ha {count:,} punti la cui x, y o z non è un numero (nan, inf o vuoto), il primo alla riga {line}. Eliminate quelle righe ed eseguite di nuovo.</translation>
    </message>
    <message>
      <source>'{path}' has a line that is not numeric x y z ({error}). Every line after the optional header line must hold numbers only.</source>
      <translation>'{path}' ha una riga che non è x y z numerica ({error}). Ogni riga dopo l'eventuale riga di intestazione deve contenere solo numeri.</translation>
    </message>
    <message>
      <source>The folder {folder} holds files that are not the tiles of {path}, and a virtual point cloud keeps its tiles in the folder of its name. Move or rename {folder}, or choose another output name; nothing was written.</source>
      <translation>La cartella {folder} contiene file che non sono i tasselli di {path}, e una nuvola di punti virtuale tiene i suoi tasselli nella cartella con il suo nome. Spostate o rinominate {folder}, o scegliete un altro nome di output; non è stato scritto nulla.</translation>
    </message>
    <message>
      <source>{folder} is in the way of the output {path}: a virtual point cloud keeps its tiles in the folder of its name. Rename or move {folder}, or choose another output name; nothing was written.</source>
      <translation>{folder} è d'intralcio all'output {path}: una nuvola di punti virtuale tiene i suoi tasselli nella cartella con il suo nome. Rinominate o spostate {folder}, o scegliete un altro nome di output; non è stato scritto nulla.</translation>
    </message>
    <message>
      <source>; blue: negative change, red: positive change, darker: larger area</source>
      <translation>; blu: variazione negativa, rosso: variazione positiva, più scuro: area maggiore</translation>
    </message>
    <message>
      <source>yes</source>
      <translation>sì</translation>
    </message>
    <message>
      <source>no</source>
      <translation>no</translation>
    </message>
    <message>
      <source>; {count} no-data values ignored</source>
      <translation>; {count} valori nulli (no-data) ignorati</translation>
    </message>
    <message>
      <source>Attribute</source>
      <translation>Attributo</translation>
    </message>
    <message>
      <source>Unit</source>
      <translation>Unità</translation>
    </message>
    <message>
      <source>Count</source>
      <translation>Numero</translation>
    </message>
    <message>
      <source>No-data</source>
      <translation>Nulli</translation>
    </message>
    <message>
      <source>Mean</source>
      <translation>Media</translation>
    </message>
    <message>
      <source>Std</source>
      <translation>Dev. std</translation>
    </message>
    <message>
      <source>Min</source>
      <translation>Min</translation>
    </message>
    <message>
      <source>Median</source>
      <translation>Mediana</translation>
    </message>
    <message>
      <source>Max</source>
      <translation>Max</translation>
    </message>
    <message>
      <source>No values of {name} to plot ({count} points, all no-data).</source>
      <translation>Nessun valore di {name} da rappresentare ({count} punti, tutti nulli).</translation>
    </message>
    <message>
      <source>; frequencies on a logarithmic axis</source>
      <translation>; frequenze su asse logaritmico</translation>
    </message>
    <message>
      <source>Map of the zones</source>
      <translation>Carta delle zone</translation>
    </message>
    <message>
      <source>Parameter</source>
      <translation>Parametro</translation>
    </message>
    <message>
      <source>Value</source>
      <translation>Valore</translation>
    </message>
    <message>
      <source>Parameters used</source>
      <translation>Parametri usati</translation>
    </message>
    <message>
      <source>Summary statistics (no-data values excluded)</source>
      <translation>Statistiche riassuntive (valori nulli esclusi)</translation>
    </message>
    <message>
      <source>Frequency (log scale)</source>
      <translation>Frequenza (scala logaritmica)</translation>
    </message>
    <message>
      <source>Frequency</source>
      <translation>Frequenza</translation>
    </message>
    <message>
      <source>Histogram of {name}: {count} values in {bins} bins of {width}</source>
      <translation>Istogramma di {name}: {count} valori in {bins} classi di {width}</translation>
    </message>
    <message>
      <source>N</source>
      <translation>N</translation>
    </message>
    <message>
      <source>E</source>
      <translation>E</translation>
    </message>
    <message>
      <source>S</source>
      <translation>S</translation>
    </message>
    <message>
      <source>W</source>
      <translation>O</translation>
    </message>
    <message>
      <source>Rose diagram of {name}: {count} directions in {bins} sectors of {width}°, petal area ∝ count; the red line is the mean direction, its length the mean resultant length</source>
      <translation>Diagramma a rosa di {name}: {count} direzioni in {bins} settori di {width}°, area dei petali ∝ numero; la linea rossa è la direzione media, la sua lunghezza la lunghezza media risultante</translation>
    </message>
    <message>
      <source>Statistic</source>
      <translation>Statistica</translation>
    </message>
    <message>
      <source>{caption}: {count} zones in map view</source>
      <translation>{caption}: {count} zone in pianta</translation>
    </message>
    <message>
      <source>{low} to {high}: {count}</source>
      <translation>da {low} a {high}: {count}</translation>
    </message>
    <message>
      <source>No values of {name} to plot (all no-data).</source>
      <translation>Nessun valore di {name} da rappresentare (tutti nulli).</translation>
    </message>
    <message>
      <source>directions</source>
      <translation>direzioni</translation>
    </message>
    <message>
      <source>mean direction (°)</source>
      <translation>direzione media (°)</translation>
    </message>
    <message>
      <source>mean resultant length R̄</source>
      <translation>lunghezza media risultante R̄</translation>
    </message>
    <message>
      <source>circular standard deviation (°)</source>
      <translation>deviazione standard circolare (°)</translation>
    </message>
    <message>
      <source>zone {zone}: {area}</source>
      <translation>zona {zone}: {area}</translation>
    </message>
    <message>
      <source>{caption}: no values to show.</source>
      <translation>{caption}: nessun valore da mostrare.</translation>
    </message>
    <message>
      <source>{caption}: no values to plot.</source>
      <translation>{caption}: nessun valore da rappresentare.</translation>
    </message>
    <message>
      <source>Circular statistics of {name} (an arithmetic mean of directions means nothing: 350° and 10° average to 0°, not 180°)</source>
      <translation>Statistiche circolari di {name} (la media aritmetica di direzioni non ha senso: la media di 350° e 10° è 0°, non 180°)</translation>
    </message>
    <message>
      <source> (columns {first}–{last} of {count})</source>
      <translation> (colonne {first}–{last} di {count})</translation>
    </message>
    <message>
      <source>Bar chart</source>
      <translation>Grafico a barre</translation>
    </message>
    <message>
      <source>Scatter</source>
      <translation>Diagramma a dispersione</translation>
    </message>
    <message>
      <source>Written by Slope Change on {date}.</source>
      <translation>Scritto da Slope Change il {date}.</translation>
    </message>
    <message>
      <source>{caption}: no zone to map.</source>
      <translation>{caption}: nessuna zona da rappresentare.</translation>
    </message>
    <message>
      <source>Measuring along the normals in the prisms</source>
      <translation>Misura lungo le normali nei prismi</translation>
    </message>
    <message>
      <source>Reusing the reference's Morphometry normals</source>
      <translation>Riuso delle normali della Morfometria del riferimento</translation>
    </message>
    <message>
      <source>No plane could be fitted: around every point the neighbours lie on one line or at one spot (duplicated or gridded points?). Check the cloud, or increase the cube half-side R.</source>
      <translation>Non è stato possibile adattare alcun piano: attorno a ogni punto i vicini giacciono su una retta o in un solo punto (punti duplicati o su griglia?). Controllate la nuvola, oppure aumentate il semilato R del cubo.</translation>
    </message>
    <message>
      <source>Fitting the reference's local planes</source>
      <translation>Adattamento dei piani locali del riferimento</translation>
    </message>
    <message>
      <source>No reference point found any compared point in its prism: the clouds {} and {} do not overlap. Check that both clouds are in the same CRS and cover the same area (reference x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; compared x {:.1f}–{:.1f}, y {:.1f}–{:.1f}), or lengthen the prism (Za).</source>
      <translation>Nessun punto di riferimento ha trovato punti confrontati nel suo prisma: le nuvole {} e {} non si sovrappongono. Controllate che entrambe le nuvole siano nello stesso SR e coprano la stessa area (riferimento x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; confrontata x {:.1f}–{:.1f}, y {:.1f}–{:.1f}), oppure allungate il prisma (Za).</translation>
    </message>
    <message>
      <source>No point has {min_points} neighbours within {size} m: the cloud is too sparse for this cube. Increase the cube half-side R or lower the minimum number of points.</source>
      <translation>Nessun punto ha {min_points} vicini entro {size} m: la nuvola è troppo rada per questo cubo. Aumentate il semilato R del cubo o riducete il numero minimo di punti.</translation>
    </message>
    <message>
      <source>{sparse:,} of {count:,} points have fewer than {min_points} neighbours in the cube: their attributes are no-data.</source>
      <translation>{sparse:,} di {count:,} punti hanno meno di {min_points} vicini nel cubo: i loro attributi sono nulli (no-data).</translation>
    </message>
    <message>
      <source>{count:,} points have neighbours on one line or at one spot only: their attributes are no-data.</source>
      <translation>{count:,} punti hanno vicini solo su una retta o in un solo punto: i loro attributi sono nulli (no-data).</translation>
    </message>
    <message>
      <source>The prism is too long for its base: Za = {length:g} m on r = {base:g} m would need {size:.3g} GB of search buffers per thread. Shorten MAX_LENGTH (Za) or widen BASE_HALF_SIDE (r); Za up to about 5000 × r works.</source>
      <translation>Il prisma è troppo lungo per la sua base: Za = {length:g} m su r = {base:g} m richiederebbe {size:.3g} GB di memoria di ricerca per thread. Accorciate MAX_LENGTH (Za) o allargate BASE_HALF_SIDE (r); Za fino a circa 5000 × r funziona.</translation>
    </message>
    <message>
      <source>The reference is a Morphometry output made with other parameters: its planes are computed again with R = {size} m.</source>
      <translation>Il riferimento è un output di Morfometria ottenuto con altri parametri: i suoi piani vengono ricalcolati con R = {size} m.</translation>
    </message>
    <message>
      <source>kept</source>
      <translation>conservato</translation>
    </message>
    <message>
      <source>classification not kept</source>
      <translation>classificazione non conservata</translation>
    </message>
    <message>
      <source>return not kept</source>
      <translation>ritorno non conservato</translation>
    </message>
    <message>
      <source>inside an exclusion area</source>
      <translation>in un'area di esclusione</translation>
    </message>
    <message>
      <source>statistical outlier</source>
      <translation>punto anomalo statistico</translation>
    </message>
    <message>
      <source>isolated point</source>
      <translation>punto isolato</translation>
    </message>
    <message>
      <source>keep chosen classes</source>
      <translation>conservare le classi scelte</translation>
    </message>
    <message>
      <source>Statistical outlier removal's k</source>
      <translation>Il k della rimozione statistica dei punti anomali</translation>
    </message>
    <message>
      <source>The isolated points' minimum neighbours</source>
      <translation>Il numero minimo di vicini dei punti isolati</translation>
    </message>
    <message>
      <source>Kept {kept:,} of {count:,} points; removed: {removed}</source>
      <translation>Conservati {kept:,} di {count:,} punti; rimossi: {removed}</translation>
    </message>
    <message>
      <source>The filters remove all {count:,} points of {cloud}: keep more classes or returns, or loosen the outlier filters.</source>
      <translation>I filtri rimuovono tutti i {count:,} punti di {cloud}: conservate più classi o ritorni, oppure allentate i filtri dei punti anomali.</translation>
    </message>
    <message>
      <source>The cloud {cloud} has no '{name}' dimension, needed to {purpose}: leave that filter off for this cloud.</source>
      <translation>La nuvola {cloud} non ha la dimensione '{name}', necessaria per {purpose}: disattivate quel filtro per questa nuvola.</translation>
    </message>
    <message>
      <source>{name} ({count:,}) is not less than the number of points of the survey ({points:,}): each point needs that many other points. Give a number well below the point count (6 to 24 neighbours are usual).</source>
      <translation>{name} ({count:,}) non è minore del numero di punti del rilievo ({points:,}): ogni punto ha bisogno di altrettanti altri punti. Indicate un numero ben al di sotto del numero di punti (di solito da 6 a 24 vicini).</translation>
    </message>
    <message>
      <source>keep the {returns} returns</source>
      <translation>conservare i ritorni {returns}</translation>
    </message>
    <message>
      <source>unknown</source>
      <translation>sconosciuto</translation>
    </message>
    <message>
      <source>Draw the stable areas as polygons (areas known not to have moved) and give them as STABLE_AREAS, or choose the method 'User value'.</source>
      <translation>Disegnate le aree stabili come poligoni (aree che sicuramente non si sono mosse) e indicatele come STABLE_AREAS, oppure scegliete il metodo 'Valore dell'utente'.</translation>
    </message>
    <message>
      <source>None of the {count} stable-area polygons contains a point of the cloud {cloud}. The cloud's extent is x {x_min:.1f}–{x_max:.1f}, y {y_min:.1f}–{y_max:.1f} (in its CRS {crs}): draw the polygons over that area, or check the layers' CRSs.</source>
      <translation>Nessuno dei {count} poligoni delle aree stabili contiene punti della nuvola {cloud}. L'estensione della nuvola è x {x_min:.1f}–{x_max:.1f}, y {y_min:.1f}–{y_max:.1f} (nel suo SR {crs}): disegnate i poligoni su quell'area, oppure controllate gli SR dei layer.</translation>
    </message>
    <message>
      <source>Stable points: {count:,}; mean {mean:.4f} m, σ {std:.4f} m, RMSE {rmse:.4f} m → level of detection {lod:.4f} m ({method})</source>
      <translation>Punti stabili: {count:,}; media {mean:.4f} m, σ {std:.4f} m, RMSE {rmse:.4f} m → livello di rilevabilità {lod:.4f} m ({method})</translation>
    </message>
    <message>
      <source>The cloud has no attribute '{name}'. Run Normal Distance first, or choose one of its numeric attributes: {names}.</source>
      <translation>La nuvola non ha l'attributo '{name}'. Eseguite prima Distanza normale, oppure scegliete uno dei suoi attributi numerici: {names}.</translation>
    </message>
    <message>
      <source>The attribute '{name}' is not numeric; choose one of: {names}.</source>
      <translation>L'attributo '{name}' non è numerico; sceglietene uno fra: {names}.</translation>
    </message>
    <message>
      <source>The attribute '{name}' holds {count} numbers per point, not one distance: choose a single-valued attribute such as avg_distance or distance.</source>
      <translation>L'attributo '{name}' contiene {count} numeri per punto, non una distanza: scegliete un attributo a valore singolo come avg_distance o distance.</translation>
    </message>
    <message>
      <source>The {count:,} points inside the stable areas all have no-data in '{field}' (no compared point in their prism). Draw the stable areas where both surveys have points.</source>
      <translation>I {count:,} punti nelle aree stabili hanno tutti '{field}' nullo (nessun punto confrontato nel loro prisma). Disegnate le aree stabili dove entrambi i rilievi hanno punti.</translation>
    </message>
    <message>
      <source>Only {count} stable points have a distance: the level of detection is unreliable with fewer than {few}. Draw larger stable areas if you can.</source>
      <translation>Solo {count} punti stabili hanno una distanza: con meno di {few} il livello di rilevabilità è inaffidabile. Se potete, disegnate aree stabili più grandi.</translation>
    </message>
    <message>
      <source>Level of detection {lod:.4f} m (user value; no stable areas)</source>
      <translation>Livello di rilevabilità {lod:.4f} m (valore dell'utente; nessuna area stabile)</translation>
    </message>
    <message>
      <source>The stable areas moved by {mean:.3f} m on average: a registration offset. Consider CORRECT_BIAS, or registering the clouds better.</source>
      <translation>Le aree stabili si sono spostate in media di {mean:.3f} m: uno scostamento di registrazione. Valutate CORRECT_BIAS, oppure registrate meglio le nuvole.</translation>
    </message>
    <message>
      <source>'{field}' is not one of Normal Distance's distances ({distances}): the level of detection is in the units of '{field}'.</source>
      <translation>'{field}' non è una delle distanze di Distanza normale ({distances}): il livello di rilevabilità è nelle unità di '{field}'.</translation>
    </message>
    <message>
      <source>typed in INITIAL_TRANSFORM</source>
      <translation>digitata in INITIAL_TRANSFORM</translation>
    </message>
    <message>
      <source>Registering on the whole overlap (the 10 % largest residuals left out)</source>
      <translation>Registrazione su tutta la sovrapposizione (escluso il 10 % dei residui più grandi)</translation>
    </message>
    <message>
      <source>whole overlap</source>
      <translation>intera sovrapposizione</translation>
    </message>
    <message>
      <source>The reference and the compared clouds do not overlap (reference x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; compared x {:.1f}–{:.1f}, y {:.1f}–{:.1f}, in their CRS): check that both are in the same CRS and cover the same slope, or give a coarse INITIAL_TRANSFORM.</source>
      <translation>La nuvola di riferimento e quella confrontata non si sovrappongono (riferimento x {:.1f}–{:.1f}, y {:.1f}–{:.1f}; confrontata x {:.1f}–{:.1f}, y {:.1f}–{:.1f}, nel loro SR): controllate che siano nello stesso SR e coprano lo stesso versante, oppure indicate una INITIAL_TRANSFORM approssimata.</translation>
    </message>
    <message>
      <source>Points per stable polygon: {counts}.</source>
      <translation>Punti per poligono stabile: {counts}.</translation>
    </message>
    <message>
      <source>Converged in {iterations} iterations on {count:,} points: rotation {rx:.4f}°, {ry:.4f}°, {rz:.4f}° about x, y, z; stable points moved by {tx:.4f}, {ty:.4f}, {tz:.4f} m; RMS {before:.4f} m → {after:.4f} m; registration error (95 % bound of the motion's error over the survey) {error:.4f} m</source>
      <translation>Convergenza in {iterations} iterazioni su {count:,} punti: rotazione {rx:.4f}°, {ry:.4f}°, {rz:.4f}° attorno a x, y, z; punti stabili spostati di {tx:.4f}, {ty:.4f}, {tz:.4f} m; RMS {before:.4f} m → {after:.4f} m; errore di registrazione (limite al 95 % dell'errore del moto sul rilievo) {error:.4f} m</translation>
    </message>
    <message>
      <source>INITIAL_TRANSFORM '{value}' is neither a file nor 16 numbers: give the text file of a 4×4 matrix, or type its 16 numbers row by row separated by spaces, as CloudCompare shows them.</source>
      <translation>INITIAL_TRANSFORM '{value}' non è né un file né 16 numeri: indicate il file di testo di una matrice 4×4, o digitatene i 16 numeri riga per riga separati da spazi, come li mostra CloudCompare.</translation>
    </message>
    <message>
      <source>The transformation file {file} is not a 4×4 matrix of numbers: it must hold 4 lines of 4 numbers separated by spaces (the last line 0 0 0 1), as CloudCompare writes them.</source>
      <translation>Il file di trasformazione {file} non è una matrice 4×4 di numeri: deve contenere 4 righe di 4 numeri separati da spazi (l'ultima riga 0 0 0 1), come le scrive CloudCompare.</translation>
    </message>
    <message>
      <source>The last line of the transformation file {file} must be 0 0 0 1 (a rigid motion); it is {line}.</source>
      <translation>L'ultima riga del file di trasformazione {file} deve essere 0 0 0 1 (un movimento rigido); è {line}.</translation>
    </message>
    <message>
      <source>The first 3 rows and columns of the transformation {file} are not a rotation (RᵀR differs from the identity by up to {deviation:.2g}, tolerance {tolerance:g}, or it mirrors): it would scale, shear or mirror the survey, which a rigid co-registration cannot. Give a rigid transformation, with enough decimals (CloudCompare writes 12).</source>
      <translation>Le prime 3 righe e colonne della trasformazione {file} non sono una rotazione (RᵀR differisce dall'identità fino a {deviation:.2g}, tolleranza {tolerance:g}, oppure specchia): scalerebbe, deformerebbe o specchierebbe il rilievo, cosa che una coregistrazione rigida non può fare. Indicate una trasformazione rigida, con abbastanza decimali (CloudCompare ne scrive 12).</translation>
    </message>
    <message>
      <source>Fitting the reference's local planes (R = {size} m)</source>
      <translation>Adattamento dei piani locali del riferimento (R = {size} m)</translation>
    </message>
    <message>
      <source>Registering on {count:,} stable points</source>
      <translation>Registrazione su {count:,} punti stabili</translation>
    </message>
    <message>
      <source>The stable areas do not determine these directions of the motion, left unmoved: {directions}. Add stable areas facing other directions to fix them.</source>
      <translation>Le aree stabili non determinano queste direzioni del moto, lasciate ferme: {directions}. Aggiungete aree stabili rivolte in altre direzioni per fissarle.</translation>
    </message>
    <message>
      <source>The fitted motion does not improve the fit significantly (test statistic {statistic:.3g}, 95 % limit {limit:.3g}): it is within what the residuals' noise allows, so the survey is left where it was (the initial transformation, or unmoved).</source>
      <translation>Il moto adattato non migliora l'adattamento in modo significativo (statistica del test {statistic:.3g}, limite al 95 % {limit:.3g}): rientra in ciò che il rumore dei residui consente, quindi il rilievo resta dov'era (la trasformazione iniziale, o fermo).</translation>
    </message>
    <message>
      <source>Nothing was written.</source>
      <translation>Non è stato scritto nulla.</translation>
    </message>
    <message>
      <source>The transformation file {file} holds more than {limit:,} bytes: a 4×4 matrix takes a few hundred. Give the text file of the matrix (4 lines of 4 numbers).</source>
      <translation>Il file di trasformazione {file} contiene più di {limit:,} byte: una matrice 4×4 ne occupa qualche centinaio. Indicate il file di testo della matrice (4 righe di 4 numeri).</translation>
    </message>
    <message>
      <source>The transformation file {file} cannot be read ({error}): give a text file of 4 lines of 4 numbers.</source>
      <translation>Il file di trasformazione {file} non si può leggere ({error}): indicate un file di testo di 4 righe di 4 numeri.</translation>
    </message>
    <message>
      <source>the point's own 95 % level of detection</source>
      <translation>il livello di rilevabilità al 95 % del punto stesso</translation>
    </message>
    <message>
      <source>M3C2's 95 % level of detection (Lague et al. 2013)</source>
      <translation>il livello di rilevabilità al 95 % di M3C2 (Lague et al. 2013)</translation>
    </message>
    <message>
      <source>Dip direction</source>
      <translation>Direzione di immersione</translation>
    </message>
    <message>
      <source>Slope, roughness and density</source>
      <translation>Pendenza, rugosità e densità</translation>
    </message>
    <message>
      <source>Distances</source>
      <translation>Distanze</translation>
    </message>
    <message>
      <source>Levels of detection</source>
      <translation>Livelli di rilevabilità</translation>
    </message>
    <message>
      <source>mean</source>
      <translation>media</translation>
    </message>
    <message>
      <source>zone</source>
      <translation>zona</translation>
    </message>
    <message>
      <source>kind</source>
      <translation>tipo</translation>
    </message>
    <message>
      <source>points</source>
      <translation>punti</translation>
    </message>
    <message>
      <source>area (m²)</source>
      <translation>area (m²)</translation>
    </message>
    <message>
      <source>map area (m²)</source>
      <translation>area in pianta (m²)</translation>
    </message>
    <message>
      <source>volume (m³)</source>
      <translation>volume (m³)</translation>
    </message>
    <message>
      <source>mean d (m)</source>
      <translation>d media (m)</translation>
    </message>
    <message>
      <source>min d (m)</source>
      <translation>d min (m)</translation>
    </message>
    <message>
      <source>max d (m)</source>
      <translation>d max (m)</translation>
    </message>
    <message>
      <source>azimuth (°)</source>
      <translation>azimut (°)</translation>
    </message>
    <message>
      <source>slope (°)</source>
      <translation>pendenza (°)</translation>
    </message>
    <message>
      <source>Latest alert levels</source>
      <translation>Livelli di allerta più recenti</translation>
    </message>
    <message>
      <source>Surveys and periods</source>
      <translation>Rilievi e periodi</translation>
    </message>
    <message>
      <source>Zone evolution</source>
      <translation>Evoluzione delle zone</translation>
    </message>
    <message>
      <source>— (not given)</source>
      <translation>— (non indicato)</translation>
    </message>
    <message>
      <source>Co-registration</source>
      <translation>Co-registrazione</translation>
    </message>
    <message>
      <source>iteration</source>
      <translation>iterazione</translation>
    </message>
    <message>
      <source>RMS of the residuals (m)</source>
      <translation>RMS dei residui (m)</translation>
    </message>
    <message>
      <source>Points whose change is significant, by each criterion (no-data points left out)</source>
      <translation>Punti con variazione significativa, per ciascun criterio (punti nulli esclusi)</translation>
    </message>
    <message>
      <source>level of detection (m)</source>
      <translation>livello di rilevabilità (m)</translation>
    </message>
    <message>
      <source>sign</source>
      <translation>segno</translation>
    </message>
    <message>
      <source>significant points</source>
      <translation>punti significativi</translation>
    </message>
    <message>
      <source>link distance (m)</source>
      <translation>distanza di collegamento (m)</translation>
    </message>
    <message>
      <source>zones</source>
      <translation>zone</translation>
    </message>
    <message>
      <source>clusters dropped (too small)</source>
      <translation>gruppi scartati (troppo piccoli)</translation>
    </message>
    <message>
      <source>Clustering: link distance = F × mean nearest-neighbour distance of the significant points of that sign</source>
      <translation>Raggruppamento: distanza di collegamento = F × distanza media dal vicino più prossimo dei punti significativi di quel segno</translation>
    </message>
    <message>
      <source>± volume (m³)</source>
      <translation>± volume (m³)</translation>
    </message>
    <message>
      <source>Zones per sign; ± volume = LoD × area summed over the zones (the error volume of a DEM of difference, as GCD reports it)</source>
      <translation>Zone per segno; ± volume = LoD × area sommato sulle zone (il volume d'errore di un DEM delle differenze, come lo riporta GCD)</translation>
    </message>
    <message>
      <source>CRS unknown, coordinates taken as metres</source>
      <translation>SR sconosciuto, coordinate prese in metri</translation>
    </message>
    <message>
      <source>Zone map</source>
      <translation>Carta delle zone</translation>
    </message>
    <message>
      <source>Change in each zone</source>
      <translation>Variazione in ogni zona</translation>
    </message>
    <message>
      <source>Zones (as the thesis' tables 3–4)</source>
      <translation>Zone (come nelle tabelle 3–4 della tesi)</translation>
    </message>
    <message>
      <source>centroid x</source>
      <translation>baricentro x</translation>
    </message>
    <message>
      <source>centroid y</source>
      <translation>baricentro y</translation>
    </message>
    <message>
      <source>centroid z</source>
      <translation>baricentro z</translation>
    </message>
    <message>
      <source>No zone exceeds the level of detection in any period.</source>
      <translation>Nessuna zona supera il livello di rilevabilità in alcun periodo.</translation>
    </message>
    <message>
      <source>survey</source>
      <translation>rilievo</translation>
    </message>
    <message>
      <source>date</source>
      <translation>data</translation>
    </message>
    <message>
      <source>Surveys in date order</source>
      <translation>Rilievi in ordine di data</translation>
    </message>
    <message>
      <source>period</source>
      <translation>periodo</translation>
    </message>
    <message>
      <source>from</source>
      <translation>dal</translation>
    </message>
    <message>
      <source>to</source>
      <translation>al</translation>
    </message>
    <message>
      <source>days</source>
      <translation>giorni</translation>
    </message>
    <message>
      <source>Zone evolution: rate = mean distance ÷ days of the period; cumulative = displacement since the first survey; -1 = detachment / depletion, 1 = deformation / accumulation.</source>
      <translation>Evoluzione delle zone: velocità = distanza media ÷ giorni del periodo; cumulato = spostamento dal primo rilievo; -1 = distacco / svuotamento, 1 = deformazione / accumulo.</translation>
    </message>
    <message>
      <source>survey date</source>
      <translation>data del rilievo</translation>
    </message>
    <message>
      <source>cumulative mean displacement (m)</source>
      <translation>spostamento medio cumulato (m)</translation>
    </message>
    <message>
      <source>RMS before (m)</source>
      <translation>RMS prima (m)</translation>
    </message>
    <message>
      <source>RMS after (m)</source>
      <translation>RMS dopo (m)</translation>
    </message>
    <message>
      <source>registration error (m, 95 % bound over the survey)</source>
      <translation>errore di registrazione (m, limite al 95 % sul rilievo)</translation>
    </message>
    <message>
      <source>motion applied</source>
      <translation>moto applicato</translation>
    </message>
    <message>
      <source>iterations</source>
      <translation>iterazioni</translation>
    </message>
    <message>
      <source>fitted points</source>
      <translation>punti adattati</translation>
    </message>
    <message>
      <source>row</source>
      <translation>riga</translation>
    </message>
    <message>
      <source>Transformation (TRANSFORM, in the compared cloud's file units): moved point = matrix × (x, y, z, 1)</source>
      <translation>Trasformazione (TRANSFORM, nelle unità del file della nuvola confrontata): punto spostato = matrice × (x, y, z, 1)</translation>
    </message>
    <message>
      <source>The motion in metres: R = Rz · Ry · Rx</source>
      <translation>Il movimento in metri: R = Rz · Ry · Rx</translation>
    </message>
    <message>
      <source>residual before</source>
      <translation>residuo prima</translation>
    </message>
    <message>
      <source>residual after</source>
      <translation>residuo dopo</translation>
    </message>
    <message>
      <source>area</source>
      <translation>area</translation>
    </message>
    <message>
      <source>mean before</source>
      <translation>media prima</translation>
    </message>
    <message>
      <source>σ before</source>
      <translation>σ prima</translation>
    </message>
    <message>
      <source>RMSE before</source>
      <translation>RMSE prima</translation>
    </message>
    <message>
      <source>mean after</source>
      <translation>media dopo</translation>
    </message>
    <message>
      <source>σ after</source>
      <translation>σ dopo</translation>
    </message>
    <message>
      <source>RMSE after</source>
      <translation>RMSE dopo</translation>
    </message>
    <message>
      <source>Residuals (m) per stable polygon, before and after. A polygon whose mean or σ after the fit stands out from the others has probably moved: leave it out.</source>
      <translation>Residui (m) per poligono stabile, prima e dopo. Un poligono la cui media o σ dopo l'adattamento si distingue dagli altri probabilmente si è mosso: escludetelo.</translation>
    </message>
    <message>
      <source>Convergence: RMS of the fitted residuals before each step and after the last</source>
      <translation>Convergenza: RMS dei residui adattati prima di ogni passo e dopo l'ultimo</translation>
    </message>
    <message>
      <source>shift of the fitted points' centroid (m)</source>
      <translation>traslazione del baricentro dei punti adattati (m)</translation>
    </message>
    <message>
      <source>outlier limit (m)</source>
      <translation>limite dei punti anomali (m)</translation>
    </message>
    <message>
      <source>reason</source>
      <translation>motivo</translation>
    </message>
    <message>
      <source>share</source>
      <translation>quota</translation>
    </message>
    <message>
      <source>Points kept and removed per reason (the first filter that removed a point)</source>
      <translation>Punti conservati e rimossi per motivo (il primo filtro che ha rimosso un punto)</translation>
    </message>
    <message>
      <source>criterion</source>
      <translation>criterio</translation>
    </message>
    <message>
      <source>rule</source>
      <translation>regola</translation>
    </message>
    <message>
      <source>valid points</source>
      <translation>punti validi</translation>
    </message>
    <message>
      <source>share (%)</source>
      <translation>quota (%)</translation>
    </message>
    <message>
      <source>all stable areas</source>
      <translation>tutte le aree stabili</translation>
    </message>
    <message>
      <source>Map of the zones (outline on each zone's plane, seen from above)</source>
      <translation>Carta delle zone (contorno sul piano di ogni zona, visto dall'alto)</translation>
    </message>
    <message>
      <source>Area of each zone (blue: negative, red: positive)</source>
      <translation>Area di ogni zona (blu: negativa, rosso: positiva)</translation>
    </message>
    <message>
      <source>why it was not drawn</source>
      <translation>perché non è stata disegnata</translation>
    </message>
    <message>
      <source>Degenerate zones</source>
      <translation>Zone degeneri</translation>
    </message>
    <message>
      <source>median (m)</source>
      <translation>mediana (m)</translation>
    </message>
    <message>
      <source>registration error (m)</source>
      <translation>errore di registrazione (m)</translation>
    </message>
    <message>
      <source>Each later survey registered onto the reference on the stable areas first</source>
      <translation>Ogni rilievo successivo registrato prima sul riferimento, sulle aree stabili</translation>
    </message>
    <message>
      <source>zone {zone} ({kind})</source>
      <translation>zona {zone} ({kind})</translation>
    </message>
    <message>
      <source>rotation about (°)</source>
      <translation>rotazione attorno a (°)</translation>
    </message>
    <message>
      <source>translation of the origin (m)</source>
      <translation>traslazione dell'origine (m)</translation>
    </message>
    <message>
      <source>motion of the stable points' centroid (m)</source>
      <translation>spostamento del baricentro dei punti stabili (m)</translation>
    </message>
    <message>
      <source>−LoD95 (median)</source>
      <translation>−LoD95 (mediana)</translation>
    </message>
    <message>
      <source>+LoD95 (median)</source>
      <translation>+LoD95 (mediana)</translation>
    </message>
    <message>
      <source>Statistics of '{field}' (m) per stable polygon and overall. A polygon whose σ or mean stands out from the others is probably not stable.</source>
      <translation>Statistiche di '{field}' (m) per poligono stabile e complessive. Un poligono la cui σ o media si distingue dalle altre probabilmente non è stabile.</translation>
    </message>
    <message>
      <source>Centroids (in the cloud's coordinates), true area (on the zone's plane) and map area (horizontal projection), volume and its uncertainty LoD × area (LoD = {lod:g} m)</source>
      <translation>Baricentri (nelle coordinate della nuvola), area reale (sul piano della zona) e area in pianta (proiezione orizzontale), volume e sua incertezza LoD × area (LoD = {lod:g} m)</translation>
    </message>
    <message>
      <source>Distribution of '{field}' over the points of each zone</source>
      <translation>Distribuzione di '{field}' sui punti di ogni zona</translation>
    </message>
    <message>
      <source>last period</source>
      <translation>ultimo periodo</translation>
    </message>
    <message>
      <source>rate (mm/h)</source>
      <translation>velocità (mm/h)</translation>
    </message>
    <message>
      <source>cumulative (m)</source>
      <translation>cumulato (m)</translation>
    </message>
    <message>
      <source>alert</source>
      <translation>allerta</translation>
    </message>
    <message>
      <source>Standard errors of the motion (from the fit's normal equations, residuals correlated within {effect:.2g} points counted once; 0 for directions the stable areas do not determine). Test of the motion: {statistic:.3g} against {limit:.3g} at 95 % — the motion is applied only above it, when it improves the fit significantly.</source>
      <translation>Errori standard del moto (dalle equazioni normali dell'adattamento, residui correlati entro {effect:.2g} punti contati una volta; 0 per le direzioni che le aree stabili non determinano). Test del moto: {statistic:.3g} contro {limit:.3g} al 95 % — il moto è applicato solo sopra il limite, quando migliora l'adattamento in modo significativo.</translation>
    </message>
    <message>
      <source>no thresholds given</source>
      <translation>nessuna soglia indicata</translation>
    </message>
    <message>
      <source>Each zone followed across the periods, at the last period it was found in: its current rate (interval rate, mm/h) and the alert level of that rate (pre-alarm above {pre_alarm}, alarm above {alarm})</source>
      <translation>Ogni zona seguita nei periodi, all'ultimo periodo in cui è stata trovata: la sua velocità attuale (velocità nell'intervallo, mm/h) e il livello di allerta di quella velocità (preallarme oltre {pre_alarm}, allarme oltre {alarm})</translation>
    </message>
    <message>
      <source>Cumulative displacement of {zone} since the first survey</source>
      <translation>Spostamento cumulato della {zone} dal primo rilievo</translation>
    </message>
    <message>
      <source>The later surveys were not in date order; they are taken in date order.</source>
      <translation>I rilievi successivi non erano in ordine di data; vengono presi in ordine di data.</translation>
    </message>
    <message>
      <source>{count} periods: {periods}</source>
      <translation>{count} periodi: {periods}</translation>
    </message>
    <message>
      <source>Period {period}: {reference} → {compared}</source>
      <translation>Periodo {period}: {reference} → {compared}</translation>
    </message>
    <message>
      <source>Period {period}: LoD {lod:.3f} m, {zones} zones</source>
      <translation>Periodo {period}: LoD {lod:.3f} m, {zones} zone</translation>
    </message>
    <message>
      <source>The survey {path} ({date}) is older than the reference {reference} ({reference_date}): the reference must be the first survey. Give the oldest survey as REFERENCE, or correct DATES.</source>
      <translation>Il rilievo {path} ({date}) è più vecchio del riferimento {reference} ({reference_date}): il riferimento deve essere il primo rilievo. Indicate il rilievo più vecchio come REFERENCE, oppure correggete DATES.</translation>
    </message>
    <message>
      <source>{period} {start} → {end} ({days} days)</source>
      <translation>{period} {start} → {end} ({days} giorni)</translation>
    </message>
    <message>
      <source>Registering {path} onto the reference</source>
      <translation>Registrazione di {path} sul riferimento</translation>
    </message>
    <message>
      <source>Normal Distance writes no attribute '{name}': choose avg_distance or distance.</source>
      <translation>Distanza normale non scrive alcun attributo '{name}': scegliete avg_distance o distance.</translation>
    </message>
    <message>
      <source>Level of detection of period {period}</source>
      <translation>Livello di rilevabilità del periodo {period}</translation>
    </message>
    <message>
      <source>DATES has {dates} dates but there are {surveys} surveys (the reference and {later} later ones): give one date YYYY-MM-DD per survey, the reference first.</source>
      <translation>DATES contiene {dates} date ma i rilievi sono {surveys} (il riferimento e {later} successivi): indicate una data AAAA-MM-GG per rilievo, prima il riferimento.</translation>
    </message>
    <message>
      <source>The survey {path} has no date in its header: give every survey's date in DATES (YYYY-MM-DD, the reference first).</source>
      <translation>Il rilievo {path} non ha una data nell'intestazione: indicate la data di ogni rilievo in DATES (AAAA-MM-GG, prima il riferimento).</translation>
    </message>
    <message>
      <source>The dates must be written YYYY-MM-DD (got '{text}').</source>
      <translation>Le date vanno scritte AAAA-MM-GG (indicato: '{text}').</translation>
    </message>
    <message>
      <source>Orienting the normals towards the sensor needs the sensor position as three finite numbers 'x, y, z' in the cloud's CRS.</source>
      <translation>Per orientare le normali verso il sensore serve la posizione del sensore come tre numeri finiti 'x, y, z' nel SR della nuvola.</translation>
    </message>
    <message>
      <source>The method 'User value' needs the level of detection in metres: set LOD_VALUE (the thesis chose 0.2 m by hand at Ricasoli).</source>
      <translation>Il metodo 'Valore dell'utente' richiede il livello di rilevabilità in metri: impostate LOD_VALUE (la tesi ha scelto a mano 0,2 m a Ricasoli).</translation>
    </message>
    <message>
      <source>Orienting the normals towards the sensor needs the sensor position as three finite numbers 'x, y, z' in the cloud's CRS (got '{text}').</source>
      <translation>Per orientare le normali verso il sensore serve la posizione del sensore come tre numeri finiti 'x, y, z' nel SR della nuvola (indicato: '{text}').</translation>
    </message>
    <message>
      <source>The multiplication factor F must be greater than 0 (got {factor}); the thesis found 12.8–13 best at San Leo.</source>
      <translation>Il fattore moltiplicativo F deve essere maggiore di 0 (indicato: {factor}); la tesi ha trovato ottimale 12,8–13 a San Leo.</translation>
    </message>
    <message>
      <source>The pre-alarm rate ({pre_alarm} mm/h) must be below the alarm rate ({alarm} mm/h); Calatabiano used 0.5 and 1.0 mm/h.</source>
      <translation>La velocità di preallarme ({pre_alarm} mm/h) deve essere inferiore a quella di allarme ({alarm} mm/h); a Calatabiano si sono usati 0,5 e 1,0 mm/h.</translation>
    </message>
    <message>
      <source>{name} must be a whole number of at least 1 (got {value}); leave it empty to switch that filter off.</source>
      <translation>{name} deve essere un numero intero pari almeno a 1 (indicato: {value}); lasciatelo vuoto per disattivare quel filtro.</translation>
    </message>
    <message>
      <source>The reference cloud is in {first} but the compared cloud is in {second}. Reproject one of them so that both use the same CRS (e.g. with PDAL or CloudCompare), or set the CRS parameter if a file's CRS is wrong.</source>
      <translation>La nuvola di riferimento è in {first} ma quella confrontata è in {second}. Riproiettatene una in modo che usino lo stesso SR (ad es. con PDAL o CloudCompare), oppure impostate il parametro CRS se l'SR di un file è sbagliato.</translation>
    </message>
    <message>
      <source>The {label} cloud has no coordinate reference system; its coordinates are taken as metres. Set the CRS parameter to give it one.</source>
      <translation>La nuvola «{label}» non ha un sistema di riferimento delle coordinate; le sue coordinate sono prese in metri. Impostate il parametro CRS per assegnargliene uno.</translation>
    </message>
    <message>
      <source>The {label} cloud is in a geographic CRS ({crs}), with coordinates in degrees. The method measures distances in metres: reproject the cloud to a projected CRS (e.g. UTM) first, or set the CRS parameter if the file's CRS is wrong.</source>
      <translation>La nuvola «{label}» è in un SR geografico ({crs}), con coordinate in gradi. Il metodo misura distanze in metri: riproiettate prima la nuvola in un SR proiettato (ad es. UTM), oppure impostate il parametro CRS se l'SR del file è sbagliato.</translation>
    </message>
    <message>
      <source>The {label} cloud's CRS ({crs}) has x/y in units of {horizontal:g} m and heights in units of {vertical:g} m: coordinates are converted to metres for the computation; all lengths, distances and areas in the results are in metres.</source>
      <translation>L'SR della nuvola «{label}» ({crs}) ha x/y in unità di {horizontal:g} m e quote in unità di {vertical:g} m: per il calcolo le coordinate sono convertite in metri; tutte le lunghezze, distanze e aree dei risultati sono in metri.</translation>
    </message>
    <message>
      <source>this computer</source>
      <translation>questo computer</translation>
    </message>
    <message>
      <source>{count:,} points: processed tile by tile on {where} (memory limit {limit:g} GB)</source>
      <translation>{count:,} punti: elaborati a tasselli su {where} (limite di memoria {limit:g} GB)</translation>
    </message>
    <message>
      <source>Reading {path}</source>
      <translation>Lettura di {path}</translation>
    </message>
    <message>
      <source>{count:,} points in the {label} cloud</source>
      <translation>{count:,} punti nella nuvola «{label}»</translation>
    </message>
    <message>
      <source>{tiles} tiles with points, {side:.1f} m a side; peak memory of this process {peak:.2f} GB</source>
      <translation>{tiles} tasselli con punti, di {side:.1f} m di lato; memoria di picco di questo processo {peak:.2f} GB</translation>
    </message>
    <message>
      <source>{count:,} points do not fit the memory limit of {limit:g} GB: give an output file for the results, or raise MEMORY_LIMIT.</source>
      <translation>{count:,} punti non stanno nel limite di memoria di {limit:g} GB: indicate un file di uscita per i risultati, oppure aumentate MEMORY_LIMIT.</translation>
    </message>
    <message>
      <source>The memory limit of {limit:g} GB is too small for neighbourhoods reaching {halo:g} units: one tile with its halo needs {tile:.2g} GB, and {share:g} tiles are computed at a time. Set the memory limit (MEMORY_LIMIT) to at least {needed:g} GB.</source>
      <translation>Il limite di memoria di {limit:g} GB è troppo basso per vicinati che arrivano a {halo:g} unità: un tassello con il suo bordo richiede {tile:.2g} GB, e si calcolano {share:g} tasselli alla volta. Portate il limite di memoria (MEMORY_LIMIT) almeno a {needed:g} GB.</translation>
    </message>
    <message>
      <source>Writing {path}</source>
      <translation>Scrittura di {path}</translation>
    </message>
    <message>
      <source>The reference points around the {total:,} points that drive the fit do not fit the memory limit of {limit:g} GB, even around a few square patches of {side:.3g} m of them. Set the memory limit (MEMORY_LIMIT) to at least {needed:g} GB.</source>
      <translation>I punti del riferimento attorno ai {total:,} punti che guidano l'adattamento non stanno nel limite di memoria di {limit:g} GB, nemmeno attorno a pochi riquadri di {side:.3g} m di lato. Impostate il limite di memoria (MEMORY_LIMIT) ad almeno {needed:g} GB.</translation>
    </message>
    <message>
      <source>The fit moved stable points by up to {motion:.3f} m, farther than the margin the reference was gathered with: gathering it again with a margin of {margin:.3f} m</source>
      <translation>L'adattamento ha spostato punti stabili fino a {motion:.3f} m, oltre il margine con cui è stato raccolto il riferimento: lo si raccoglie di nuovo con un margine di {margin:.3f} m</translation>
    </message>
    <message>
      <source>The fit kept moving the stable points farther than the reference gathered around them ({motion:.3f} m). Give a coarse INITIAL_TRANSFORM or a smaller largest correspondence distance.</source>
      <translation>L'adattamento ha continuato a spostare i punti stabili oltre il riferimento raccolto attorno a essi ({motion:.3f} m). Indicate una INITIAL_TRANSFORM approssimativa o una distanza massima di corrispondenza più piccola.</translation>
    </message>
    <message>
      <source>The reference points around all {total:,} points that drive the fit (the stable points, or every compared point without stable areas) do not fit the memory limit of {limit:g} GB: the fit is driven by the {kept:,} of them ({percent:.2g} %) inside {taken:,} of {patches:,} square patches of {side:.3g} m spread evenly over the survey. Raise MEMORY_LIMIT to fit on all of them.</source>
      <translation>I punti del riferimento attorno a tutti i {total:,} punti che guidano l'adattamento (i punti stabili, oppure tutti i punti del rilievo confrontato senza aree stabili) non stanno nel limite di memoria di {limit:g} GB: l'adattamento è guidato dai {kept:,} di essi ({percent:.2g} %) dentro {taken:,} dei {patches:,} riquadri di {side:.3g} m di lato, distribuiti uniformemente sul rilievo. Aumentate MEMORY_LIMIT per adattare su tutti.</translation>
    </message>
    <message>
      <source>The stable points do not fit the memory limit of {limit:g} GB with the reference around them: the fit is driven by {kept:,} of them, taken regularly, of {total:,}. Raise MEMORY_LIMIT to fit on all of them.</source>
      <translation>I punti stabili non stanno nel limite di memoria di {limit:g} GB insieme al riferimento attorno a essi: l'adattamento è guidato da {kept:,} di essi, presi a intervalli regolari, su {total:,}. Aumentate MEMORY_LIMIT per adattare su tutti.</translation>
    </message>
    <message>
      <source>'{path}' has no field '{field}': choose the distance field of a Normal Distance output.</source>
      <translation>'{path}' non ha il campo '{field}': scegliete il campo della distanza di un output di Distanza normale.</translation>
    </message>
    <message>
      <source>The stable areas hold {count:,} points, more than the memory limit of {limit:g} GB can keep for the Level of Detection. Draw smaller stable areas, or raise the memory limit.</source>
      <translation>Le aree stabili contengono {count:,} punti, più di quanti il limite di memoria di {limit:g} GB possa tenere per il Livello di rilevabilità. Disegnate aree stabili più piccole, oppure aumentate il limite di memoria.</translation>
    </message>
    <message>
      <source>other (not ground)</source>
      <translation>altro (non terreno)</translation>
    </message>
    <message>
      <source>ground or rock</source>
      <translation>terreno o roccia</translation>
    </message>
    <message>
      <source>low vegetation</source>
      <translation>vegetazione bassa</translation>
    </message>
    <message>
      <source>medium vegetation</source>
      <translation>vegetazione media</translation>
    </message>
    <message>
      <source>high vegetation</source>
      <translation>vegetazione alta</translation>
    </message>
    <message>
      <source>Points per class</source>
      <translation>Punti per classe</translation>
    </message>
    <message>
      <source>Ground filter</source>
      <translation>Filtro del terreno</translation>
    </message>
    <message>
      <source>Classes</source>
      <translation>Classi</translation>
    </message>
    <message>
      <source>Height above the ground surface</source>
      <translation>Altezza sulla superficie del terreno</translation>
    </message>
    <message>
      <source>Vegetation classification</source>
      <translation>Classificazione della vegetazione</translation>
    </message>
    <message>
      <source>Training</source>
      <translation>Addestramento</translation>
    </message>
    <message>
      <source>log-odds of vegetation (boundary at 0)</source>
      <translation>log-odds della vegetazione (confine a 0)</translation>
    </message>
    <message>
      <source>linear discriminant of the features</source>
      <translation>discriminante lineare delle caratteristiche</translation>
    </message>
    <message>
      <source>No training example: no point is classified 2 (ground or rock) or 3 to 5 (vegetation). Classify a part of the cloud, or draw training areas.</source>
      <translation>Nessun esempio di addestramento: nessun punto è classificato 2 (terreno o roccia) o da 3 a 5 (vegetazione). Classificate una parte della nuvola, o disegnate aree di addestramento.</translation>
    </message>
    <message>
      <source>scales (m)</source>
      <translation>scale (m)</translation>
    </message>
    <message>
      <source>features</source>
      <translation>caratteristiche</translation>
    </message>
    <message>
      <source>ground or rock examples</source>
      <translation>esempi di terreno o roccia</translation>
    </message>
    <message>
      <source>vegetation examples</source>
      <translation>esempi di vegetazione</translation>
    </message>
    <message>
      <source>The examples in the classifier's plane, with its decision boundary</source>
      <translation>Gli esempi nel piano del classificatore, con il suo confine di decisione</translation>
    </message>
    <message>
      <source>Trained on {ground:,} ground or rock and {vegetation:,} vegetation examples: cross-validated accuracy {accuracy:.1%}.</source>
      <translation>Addestrato su {ground:,} esempi di terreno o roccia e {vegetation:,} di vegetazione: accuratezza in validazione incrociata {accuracy:.1%}.</translation>
    </message>
    <message>
      <source>The classifier file {name}</source>
      <translation>Il file del classificatore {name}</translation>
    </message>
    <message>
      <source>measure</source>
      <translation>misura</translation>
    </message>
    <message>
      <source>value</source>
      <translation>valore</translation>
    </message>
    <message>
      <source>The classifier file {name} is damaged (its features do not match its settings): train the classifier again.</source>
      <translation>Il file del classificatore {name} è danneggiato (le sue caratteristiche non corrispondono alle sue impostazioni): addestrate di nuovo il classificatore.</translation>
    </message>
    <message>
      <source>No point of the cloud lies in the training areas: draw them over the cloud (its points span x {x0:.1f} to {x1:.1f}, y {y0:.1f} to {y1:.1f}), in any CRS.</source>
      <translation>Nessun punto della nuvola cade nelle aree di addestramento: disegnatele sopra la nuvola (i suoi punti vanno da x {x0:.1f} a {x1:.1f}, y da {y0:.1f} a {y1:.1f}), in qualsiasi SR.</translation>
    </message>
    <message>
      <source>cross-validated accuracy</source>
      <translation>accuratezza in validazione incrociata</translation>
    </message>
    <message>
      <source>cross-validated kappa</source>
      <translation>kappa in validazione incrociata</translation>
    </message>
    <message>
      <source>ground recall</source>
      <translation>richiamo del terreno</translation>
    </message>
    <message>
      <source>vegetation recall</source>
      <translation>richiamo della vegetazione</translation>
    </message>
    <message>
      <source>{folds}-fold cross-validation on the examples</source>
      <translation>validazione incrociata in {folds} parti sugli esempi</translation>
    </message>
    <message>
      <source>The classifier file {name} cannot be read: choose a saved classifier.</source>
      <translation>Il file del classificatore {name} non si può leggere: scegliete un classificatore salvato.</translation>
    </message>
    <message>
      <source>cell size</source>
      <translation>dimensione della cella</translation>
    </message>
    <message>
      <source>largest window</source>
      <translation>finestra massima</translation>
    </message>
    <message>
      <source>height threshold</source>
      <translation>soglia di altezza</translation>
    </message>
    <message>
      <source>The steepest terrain slope must be between 0 and 90 degrees (got {value:g}).</source>
      <translation>La pendenza massima del terreno deve essere tra 0 e 90 gradi (ricevuto {value:g}).</translation>
    </message>
    <message>
      <source>The ground filter's {name} must be positive (got {value:g} m).</source>
      <translation>Il parametro {name} del filtro del terreno deve essere positivo (ricevuto {value:g} m).</translation>
    </message>
    <message>
      <source>detachment / depletion</source>
      <translation>distacco / svuotamento</translation>
    </message>
    <message>
      <source>deformation / accumulation</source>
      <translation>deformazione / accumulo</translation>
    </message>
    <message>
      <source>negative</source>
      <translation>negative</translation>
    </message>
    <message>
      <source>positive</source>
      <translation>positive</translation>
    </message>
    <message>
      <source>No zone: the {count:,} significant points form only clusters smaller than {min_points} points, which were dropped. Lower the minimum points per zone or raise F. The zones layer is empty.</source>
      <translation>Nessuna zona: i {count:,} punti significativi formano solo gruppi con meno di {min_points} punti, che sono stati scartati. Riducete il numero minimo di punti per zona o aumentate F. Il layer delle zone è vuoto.</translation>
    </message>
    <message>
      <source>No zone: no change exceeds the level of detection of {lod} m in '{field}'. The zones layer is empty.</source>
      <translation>Nessuna zona: nessuna variazione supera il livello di rilevabilità di {lod} m in '{field}'. Il layer delle zone è vuoto.</translation>
    </message>
    <message>
      <source>The level of detection must be greater than 0 m (got {lod}): compute it with Level of Detection, or give the noise level of your surveys.</source>
      <translation>Il livello di rilevabilità deve essere maggiore di 0 m (indicato: {lod}): calcolatelo con Livello di rilevabilità, oppure indicate il livello di rumore dei vostri rilievi.</translation>
    </message>
    <message>
      <source>F = {factor:g} is below {whole:g}, the factor from which a randomly sampled zone of 200–20,000 points stays one zone (with probability 95 %): zones may break into fragments and lose area. Use F ≥ {whole:g} (the thesis used 12.8–13).</source>
      <translation>F = {factor:g} è inferiore a {whole:g}, il fattore dal quale una zona campionata a caso di 200–20.000 punti resta un'unica zona (con probabilità del 95 %): le zone possono spezzarsi in frammenti e perdere area. Usate F ≥ {whole:g} (la tesi ha usato 12,8–13).</translation>
    </message>
    <message>
      <source>{sign}: {count:,} significant points, link distance {link:.3f} m, {zones} zones, {dropped} clusters smaller than {min_points} points dropped</source>
      <translation>{sign}: {count:,} punti significativi, distanza di collegamento {link:.3f} m, {zones} zone, {dropped} gruppi con meno di {min_points} punti scartati</translation>
    </message>
    <message>
      <source>A zone of {count} points was not drawn: {reason}</source>
      <translation>Una zona di {count} punti non è stata disegnata: {reason}</translation>
    </message>
    <message>
      <source>&lt;p&gt;Runs the thesis' framework on a &lt;b&gt;series of surveys&lt;/b&gt; (San Leo had five scans, each
compared with the first: periods A–D): for every period the normal distances (as Normal
Distance) and the zones (as Cluster Zones), under a level of detection from the stable areas
(per period, or one pooled over the whole series) or given by the user; then it follows each
zone across the periods and computes its &lt;b&gt;rate&lt;/b&gt;.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Surveys&lt;/b&gt;: the reference (the first survey) and the later surveys, as point cloud
layers of the project or files (LAS/LAZ also without PDAL). Their
dates come from the files' headers (LAS creation date) or from &lt;b&gt;DATES&lt;/b&gt;
(YYYY-MM-DD, the reference first, then the later surveys in the order given). Later surveys
out of date order are taken in date order; a survey older than the reference is refused.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Periods&lt;/b&gt;: each survey against the reference (cumulative change, the thesis), or each
against the one before (incremental change; the cumulative displacement is then the sum).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Zone evolution table&lt;/b&gt; (one row per zone and period): track_id (the same zone across
periods, matched by overlap of their points), period, dates, days, area_m2, mean_dist_m,
volume_m3, &lt;b&gt;rate_m_per_day&lt;/b&gt; = mean_dist_m ÷ days, &lt;b&gt;rate_mm_per_h&lt;/b&gt;, cumulative_dist_m,
and the change since the zone's previous survey: interval_days, interval_change_m and
&lt;b&gt;interval_rate_mm_per_h&lt;/b&gt;, then the alert and the period's level of detection lod_m (each
name ends with its unit: m, m2, m3, days, per day, per hour). Against the reference the period's rate averages everything
since the first survey, so an acceleration shows in the interval rate first; the &lt;b&gt;alert&lt;/b&gt;
level follows it: with rate thresholds (mm/h) each zone and period is "ordinary",
"pre-alarm" (|interval rate| above the pre-alarm rate) or "alarm" (above the alarm rate) — the
Calatabiano early-warning levels (pre-alarm 0.5–1.0 mm/h, alarm above 1.0 mm/h).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: a folder with each period's Normal Distance cloud (distances_A.copc.laz…),
the zones of every period in one layer (fields period and track_id added), the evolution
table and a report with a line chart of each zone's cumulative displacement over time.&lt;/p&gt;
&lt;p&gt;A survey that does not overlap the reference is named in the error.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Large surveys&lt;/b&gt; (advanced &lt;b&gt;MEMORY_LIMIT&lt;/b&gt;, GB, and &lt;b&gt;DASK_SCHEDULER&lt;/b&gt;): when a
survey needs more than the memory limit, or a Dask scheduler is given, the series runs tile by
tile with the same numbers, period clouds and zones as in memory: each period is measured tile
by tile into its .copc.laz, the stable distances and the zones are read back from it tile by
tile (zones merged across tile borders), and the points of every zone (32 bytes each) are kept
to follow the zones across the periods. With REGISTER, each later survey is first registered
onto the reference tile by tile (as Co-registration registers large surveys) into a temporary
cloud, removed at the end.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Applica il metodo della tesi a una &lt;b&gt;serie di rilievi&lt;/b&gt; (a San Leo cinque scansioni,
ciascuna confrontata con la prima: periodi A–D): per ogni periodo le distanze normali (come
Distanza normale) e le zone (come Zone per raggruppamento), con un livello di rilevabilità
ricavato dalle aree stabili (per periodo, o uno unico per tutta la serie) o dato dall'utente;
poi segue ogni zona nei periodi successivi e ne calcola la &lt;b&gt;velocità&lt;/b&gt;.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Rilievi&lt;/b&gt;: il riferimento (il primo rilievo) e i rilievi successivi, come layer di
nuvole di punti del progetto o come file (LAS/LAZ anche senza PDAL). Le date si leggono
nelle intestazioni dei file (data di creazione LAS) o in &lt;b&gt;DATES&lt;/b&gt; (AAAA-MM-GG, prima il
riferimento, poi i rilievi successivi nell'ordine dato). I rilievi successivi fuori ordine
vengono presi in ordine di data; un rilievo più vecchio del riferimento è rifiutato.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Periodi&lt;/b&gt;: ogni rilievo rispetto al riferimento (variazione cumulata, come nella tesi),
oppure ciascuno rispetto al precedente (variazione incrementale; lo spostamento cumulato è
allora la somma).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Tabella dell'evoluzione delle zone&lt;/b&gt; (una riga per zona e periodo): track_id (la stessa
zona nei diversi periodi, riconosciuta dalla sovrapposizione dei suoi punti), period, date,
days, area_m2, mean_dist_m, volume_m3, &lt;b&gt;rate_m_per_day&lt;/b&gt; = mean_dist_m ÷ giorni,
&lt;b&gt;rate_mm_per_h&lt;/b&gt;, cumulative_dist_m, e la variazione dal rilievo precedente della zona:
interval_days, interval_change_m e &lt;b&gt;interval_rate_mm_per_h&lt;/b&gt;, poi alert e il livello di
rilevabilità del periodo lod_m (ogni nome termina con la sua unità: m, m2, m3, giorni, al
giorno, all'ora). Rispetto al riferimento la
velocità del periodo è una media su tutto il tempo dal primo rilievo, quindi
un'accelerazione si vede prima nella velocità dell'intervallo; il livello di &lt;b&gt;allerta&lt;/b&gt; la
segue: con soglie di velocità (mm/h) ogni zona e periodo è "ordinario", "preallarme"
(|velocità dell'intervallo| oltre la soglia di preallarme) o "allarme" (oltre la soglia di
allarme) — i livelli di preallerta di Calatabiano (preallarme 0,5–1,0 mm/h, allarme oltre
1,0 mm/h).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Output&lt;/b&gt;: una cartella con la nuvola di Distanza normale di ogni periodo
(distances_A.copc.laz…), le zone di tutti i periodi in un solo layer (con i campi period e
track_id), la tabella dell'evoluzione e un rapporto con il grafico dello spostamento cumulato
di ogni zona nel tempo.&lt;/p&gt;
&lt;p&gt;Un rilievo che non si sovrappone al riferimento viene indicato nell'errore.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Rilievi grandi&lt;/b&gt; (parametri avanzati &lt;b&gt;MEMORY_LIMIT&lt;/b&gt;, GB, e &lt;b&gt;DASK_SCHEDULER&lt;/b&gt;): quando un rilievo richiede più del limite di memoria, o è indicato
uno scheduler Dask, la serie è elaborata a tasselli con gli stessi numeri, le stesse nuvole dei
periodi e le stesse zone che in memoria: ogni periodo è misurato a tasselli nel suo .copc.laz,
le distanze stabili e le zone sono rilette da esso a tasselli (zone unite attraverso i bordi
dei tasselli), e i punti di ogni zona (32 byte ciascuno) sono conservati per seguire le zone
nei periodi. Con REGISTER, ogni rilievo successivo è prima registrato sul riferimento a
tasselli (come Co-registrazione registra i rilievi grandi) in una nuvola temporanea, rimossa
alla fine.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Tells &lt;b&gt;vegetation&lt;/b&gt; from &lt;b&gt;ground and rock&lt;/b&gt; in any point cloud — UAV
photogrammetry or TLS without classes or returns too — with a classifier trained from
examples, in the manner of CANUPO (Brodu &amp;amp; Lague 2012): each point is described by the
shape of its neighbourhood at several &lt;b&gt;scales&lt;/b&gt; (the cube half-sides R), its
dimensionality — how much it looks like a line (a branch), a plane (ground, a rock face) or
a volume (a bush, a crown), from the eigenvalues of the neighbours' covariance — and by its
height above the Ground Filter's surface.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Examples&lt;/b&gt; (give exactly one):&lt;/p&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;TRAINING_CLOUD&lt;/b&gt;: a cloud whose classification gives the classes (2 ground or rock,
3 to 5 vegetation; other codes ignored), e.g. a part of the survey classified by hand or an
earlier epoch. Its examples are taken in the survey's proportions;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;TRAINING_AREAS&lt;/b&gt; with &lt;b&gt;CLASS_FIELD&lt;/b&gt;: polygons drawn over the input around
patches of each class (the field holds 2, 3, 4, 5 or the words ground, rock, vegetation).
Each class weighs the same; in a vegetation polygon the points on the ground are left out;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;CLASSIFIER&lt;/b&gt;: a classifier saved by an earlier run (&lt;b&gt;CLASSIFIER_OUTPUT&lt;/b&gt;), so that
one classifier serves a whole series of surveys.&lt;/li&gt;
&lt;/ul&gt;
&lt;p&gt;The output is the input with &lt;b&gt;classification&lt;/b&gt; 2 for ground or rock and 3, 4, 5 for low
(under 0.5 m above the ground), medium (under 2 m) and high vegetation, &lt;b&gt;confidence&lt;/b&gt;
(0.5–1, the probability of the class given) and &lt;b&gt;height_above_ground&lt;/b&gt; (m). The report
draws the examples in the classifier's plane with its decision boundary, as CANUPO does,
with the cross-validated accuracy on the examples and the points per class.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Choosing the scales&lt;/b&gt;: from a few point spacings to about the size of the bushes
(0.5, 1, 2 m by default for UAV and TLS clouds; 1, 2, 4 m for ALS). The features need at
least 3 neighbours at a scale.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Distingue la &lt;b&gt;vegetazione&lt;/b&gt; dal &lt;b&gt;terreno e dalla roccia&lt;/b&gt; in qualsiasi nuvola di
punti — anche fotogrammetria UAV o TLS senza classi né ritorni — con un classificatore
addestrato da esempi, alla maniera di CANUPO (Brodu &amp;amp; Lague 2012): ogni punto è descritto
dalla forma del suo intorno a più &lt;b&gt;scale&lt;/b&gt; (i semilati R dei cubi), la sua dimensionalità —
quanto somiglia a una linea (un ramo), a un piano (terreno, una parete di roccia) o a un volume
(un cespuglio, una chioma), dagli autovalori della covarianza dei vicini — e dalla sua altezza
sulla superficie del Filtro del terreno.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Esempi&lt;/b&gt; (datene uno solo):&lt;/p&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;TRAINING_CLOUD&lt;/b&gt;: una nuvola la cui classificazione dà le classi (2 terreno o roccia,
da 3 a 5 vegetazione; gli altri codici sono ignorati), per esempio una parte del rilievo
classificata a mano o un'epoca precedente. I suoi esempi sono presi nelle proporzioni del
rilievo;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;TRAINING_AREAS&lt;/b&gt; con &lt;b&gt;CLASS_FIELD&lt;/b&gt;: poligoni disegnati sopra l'input attorno a
zone di ciascuna classe (il campo contiene 2, 3, 4, 5 o le parole ground, rock, vegetation).
Ogni classe pesa uguale; in un poligono di vegetazione i punti sul terreno sono esclusi;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;CLASSIFIER&lt;/b&gt;: un classificatore salvato da un'esecuzione precedente
(&lt;b&gt;CLASSIFIER_OUTPUT&lt;/b&gt;), così un solo classificatore serve un'intera serie di rilievi.&lt;/li&gt;
&lt;/ul&gt;
&lt;p&gt;L'output è l'input con &lt;b&gt;classification&lt;/b&gt; 2 per terreno o roccia e 3, 4, 5 per
vegetazione bassa (meno di 0,5 m sul terreno), media (meno di 2 m) e alta, &lt;b&gt;confidence&lt;/b&gt;
(0,5–1, la probabilità della classe data) e &lt;b&gt;height_above_ground&lt;/b&gt; (m). Il report disegna
gli esempi nel piano del classificatore con il suo confine di decisione, come fa CANUPO, con
l'accuratezza in validazione incrociata sugli esempi e i punti per classe.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Scelta delle scale&lt;/b&gt;: da qualche spaziatura dei punti fino a circa la dimensione dei
cespugli (0,5, 1, 2 m di default per nuvole UAV e TLS; 1, 2, 4 m per ALS). Le caratteristiche
richiedono almeno 3 vicini a una scala.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Cleans a survey before comparison: keeps chosen LAS classes and returns, removes points
inside hand-drawn exclusion polygons (vegetation, as the thesis cleaned San Leo and
Ricasoli by hand), statistical outliers and isolated points (thesis 2, 5.1.2). The filters
run in this order, each on the points the previous ones kept; a removed point carries the
reason of the first filter that removed it.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Classes&lt;/b&gt;: LAS classification numbers kept, separated by commas (e.g. 2 for ground);
empty keeps every class. &lt;b&gt;Returns&lt;/b&gt;: all, first (return number 1), last (return number =
number of returns) or single (one return).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Exclusion areas&lt;/b&gt;: a polygon layer in any CRS; points inside (in map view, x, y) are
removed.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Statistical outlier removal&lt;/b&gt;: the mean distance of each point to its k nearest
neighbours (SOR_NEIGHBOURS); points whose mean lies beyond mean + n·σ of all these means
(SOR_STD_RATIO) are removed. Empty k switches it off.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Isolated points&lt;/b&gt;: points with fewer than N other points (MIN_NEIGHBOURS) within the
radius (m) are removed. Empty N switches it off. k and N must be at least 1.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: the cleaned cloud (every dimension kept); optionally the removed points as
their own cloud with a &lt;i&gt;reason&lt;/i&gt; attribute (1 classification, 2 return, 3 exclusion area,
4 statistical outlier, 5 isolated point); the counts per reason (KEPT_POINTS,
CLASSIFICATION_POINTS, RETURN_POINTS, EXCLUDED_AREA_POINTS, STATISTICAL_OUTLIER_POINTS,
ISOLATED_POINTS) in the log, the results and the report, and the limit mean + n·σ of
statistical outlier removal (OUTLIER_LIMIT, m; empty when it is off).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Large surveys&lt;/b&gt; (advanced &lt;b&gt;MEMORY_LIMIT&lt;/b&gt;, GB, and &lt;b&gt;DASK_SCHEDULER&lt;/b&gt;): when a
survey needs more than the memory limit, or a Dask scheduler is given, the cloud is cleaned
tile by tile with the same result as in memory: the same points kept, the same points removed
with the same reason. The k nearest neighbours of each point are searched in its tile grown
until they are certain (a sparse area makes its tiles look farther), the limit mean + n·σ is
computed over all the tiles, and both clouds are written as the tiles finish, in any output
format (.copc.laz, .vpc, .las, .laz or text).&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Pulisce un rilievo prima del confronto: conserva le classi LAS e i ritorni scelti, rimuove i punti
dentro poligoni di esclusione disegnati a mano (vegetazione, come la tesi pulì a mano San Leo e
Ricasoli), i punti anomali statistici e i punti isolati (tesi 2, 5.1.2). I filtri
si applicano in questo ordine, ciascuno sui punti conservati dai precedenti; un punto rimosso porta il
motivo del primo filtro che lo ha rimosso.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Classi&lt;/b&gt;: numeri di classificazione LAS conservati, separati da virgole (es. 2 per il terreno);
vuoto conserva tutte le classi. &lt;b&gt;Ritorni&lt;/b&gt;: tutti, primo (numero di ritorno 1), ultimo (numero di ritorno =
numero di ritorni) o unico (un solo ritorno).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Aree di esclusione&lt;/b&gt;: uno strato di poligoni in qualsiasi SR; i punti all'interno (in pianta, x, y) sono
rimossi.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Rimozione statistica dei punti anomali&lt;/b&gt;: la distanza media di ogni punto dai suoi k vicini più prossimi
(SOR_NEIGHBOURS); i punti la cui media supera media + n·σ di tutte queste medie
(SOR_STD_RATIO) sono rimossi. k vuoto la disattiva.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Punti isolati&lt;/b&gt;: i punti con meno di N altri punti (MIN_NEIGHBOURS) entro il
raggio (m) sono rimossi. N vuoto lo disattiva. k e N devono essere almeno 1.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Risultati&lt;/b&gt;: la nuvola pulita (ogni dimensione conservata); a scelta i punti rimossi come
nuvola a sé con un attributo &lt;i&gt;reason&lt;/i&gt; (1 classificazione, 2 ritorno, 3 area di esclusione,
4 punto anomalo statistico, 5 punto isolato); i conteggi per motivo (KEPT_POINTS,
CLASSIFICATION_POINTS, RETURN_POINTS, EXCLUDED_AREA_POINTS, STATISTICAL_OUTLIER_POINTS,
ISOLATED_POINTS) nel registro, nei risultati e nel rapporto, e il limite media + n·σ della
rimozione statistica dei punti anomali (OUTLIER_LIMIT, m; vuoto quando è disattivata).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Rilievi grandi&lt;/b&gt; (parametri avanzati &lt;b&gt;MEMORY_LIMIT&lt;/b&gt;, GB, e &lt;b&gt;DASK_SCHEDULER&lt;/b&gt;): quando un
rilievo richiede più del limite di memoria, o è indicato uno scheduler Dask, la nuvola è pulita
a tasselli con lo stesso risultato che in memoria: gli stessi punti conservati, gli stessi punti rimossi
con lo stesso motivo. I k vicini più prossimi di ogni punto sono cercati nel suo tassello allargato
finché sono certi (in un'area rada i tasselli cercano più lontano), il limite media + n·σ è
calcolato su tutti i tasselli, ed entrambe le nuvole sono scritte man mano che i tasselli finiscono, in qualsiasi
formato di uscita (.copc.laz, .vpc, .las, .laz o testo).&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Groups the points whose change exceeds the &lt;b&gt;level of detection&lt;/b&gt; into zones and
writes each zone as a polygon with its area and attributes (thesis 4.3, Routine 2).&lt;/p&gt;
&lt;p&gt;Points with |field| &amp;gt; LoD are split into a &lt;b&gt;negative&lt;/b&gt; and a &lt;b&gt;positive&lt;/b&gt; set
and each set is clustered. &lt;b&gt;Linkage&lt;/b&gt; (the thesis' method, made independent of the point
order): two points belong to one zone when a chain of significant points joins them with no
gap longer than F × the mean nearest-neighbour distance of the significant points (single
linkage). &lt;b&gt;DBSCAN&lt;/b&gt; also asks each core point to have a minimum number of neighbours
within that distance, so isolated noisy points (vegetation, Ricasoli) do not bridge zones.
Zones with fewer points than the minimum are dropped and counted in the report.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Choosing F&lt;/b&gt;: the thesis found F = 12.8–13 best at San Leo — the reference value. Do
not go below &lt;b&gt;4.3&lt;/b&gt;: on randomly sampled surfaces a smaller F breaks a zone into
fragments (and loses their area), because the gaps between random points are often several
times their mean spacing. Measured on uniformly sampled discs (200, 1,000, 5,000 and 20,000
points): the disc is one cluster with probability ≥ 95 % from F = 3.99, 4.14, 4.28 and 4.30;
99 % of its points are in one cluster from F = 3.44, 3.25, 3.04 and 2.91. (The percolation
threshold of an unbounded random sample, about 2.4, is not enough for a whole zone.) The log
warns when F is below 4.3. DBSCAN needs at least as large an F. Too large an F joins zones
that are that far apart: on the mountain sample F = 2 to 13 give the same two zones.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Area&lt;/b&gt; (thesis 4.3.2): the zone's points are rotated into their own best-fit plane
(SVD), outlined by a hull in that plane and triangulated (Delaunay, Heron's formula):
&lt;b&gt;area_m2&lt;/b&gt; is the true surface area, which on a cliff is far larger than the planimetric
&lt;b&gt;map_area_m2&lt;/b&gt;. The convex hull is the thesis'; the concave hull (ratio 0–1, 1 = convex)
follows irregular zones more closely. The outline is written as a 3D polygon (PolygonZ) lying
on the zone's plane, so it drapes on the cliff in QGIS 3D.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Attributes&lt;/b&gt;: zone_id, sign (+1/−1), kind (with the first survey as reference,
negative = "detachment / depletion", positive = "deformation / accumulation"; if the reference
is the later survey the reverse holds), n_points, area_m2, map_area_m2, mean/min/max_dist,
mean_dx/dy/dz, volume_m3 (area × mean distance, signed: a first estimate), azimuth and slope
of the zone's plane, mean roughness and density (when the input has them), centroid, and the
LoD and F used.&lt;/p&gt;
&lt;p&gt;A LoD above every distance gives an empty zones layer and a log line, not an error.
Zones whose points are collinear are reported, not drawn.&lt;/p&gt;
&lt;p&gt;The zones load styled: negative in blues, positive in reds, graded by area.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Raggruppa in zone i punti la cui variazione supera il &lt;b&gt;livello di rilevabilità&lt;/b&gt; e
scrive ogni zona come poligono con la sua area e i suoi attributi (tesi 4.3, Routine 2).&lt;/p&gt;
&lt;p&gt;I punti con |campo| &amp;gt; LoD sono divisi in un insieme &lt;b&gt;negativo&lt;/b&gt; e uno
&lt;b&gt;positivo&lt;/b&gt;, e ciascun insieme è raggruppato. &lt;b&gt;Concatenamento&lt;/b&gt; (il metodo della tesi,
reso indipendente dall'ordine dei punti): due punti appartengono a una zona quando una catena
di punti significativi li unisce senza salti più lunghi di F × la distanza media dal vicino più
prossimo dei punti significativi (legame singolo). &lt;b&gt;DBSCAN&lt;/b&gt; chiede inoltre a ogni punto
centrale un numero minimo di vicini entro quella distanza, così che punti isolati e rumorosi
(vegetazione, Ricasoli) non colleghino zone diverse. Le zone con meno punti del minimo vengono
scartate e contate nel rapporto.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Scelta di F&lt;/b&gt;: la tesi ha trovato a San Leo che F = 12,8–13 è il migliore — il valore
di riferimento. Non scendete sotto &lt;b&gt;4,3&lt;/b&gt;: su superfici campionate a caso un F più piccolo
spezza una zona in frammenti (e ne perde l'area), perché i vuoti tra punti casuali sono spesso
alcune volte la loro spaziatura media. Misurato su dischi campionati uniformemente (200, 1.000,
5.000 e 20.000 punti): il disco è un solo gruppo con probabilità ≥ 95 % da F = 3,99, 4,14, 4,28
e 4,30; il 99 % dei suoi punti è in un solo gruppo da F = 3,44, 3,25, 3,04 e 2,91. (La soglia di
percolazione di un campione casuale illimitato, circa 2,4, non basta per una zona intera.) Il
log avverte quando F è sotto 4,3. DBSCAN richiede un F almeno altrettanto grande. Un F troppo
grande unisce zone che distano fino a tanto: sul campione della montagna F da 2 a 13 dà le
stesse due zone.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Area&lt;/b&gt; (tesi 4.3.2): i punti della zona sono ruotati nel loro piano di miglior
adattamento (SVD), contornati da un inviluppo in quel piano e triangolati (Delaunay, formula
di Erone): &lt;b&gt;area_m2&lt;/b&gt; è l'area reale della superficie, che su una parete è molto maggiore
dell'area planimetrica &lt;b&gt;map_area_m2&lt;/b&gt;. L'inviluppo convesso è quello della tesi;
l'inviluppo concavo (rapporto 0–1, 1 = convesso) segue meglio le zone irregolari. Il contorno è
scritto come poligono 3D (PolygonZ) giacente sul piano della zona, così che si adagia sulla
parete in QGIS 3D.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Attributi&lt;/b&gt;: zone_id, sign (+1/−1), kind (con il primo rilievo come riferimento,
negativo = "distacco / svuotamento", positivo = "deformazione / accumulo"; se il riferimento è
il rilievo successivo vale il contrario), n_points, area_m2, map_area_m2, mean/min/max_dist,
mean_dx/dy/dz, volume_m3 (area × distanza media, con segno: una prima stima), azimut e
inclinazione del piano della zona, rugosità e densità medie (se l'ingresso le ha), centroide,
e il LoD e l'F usati.&lt;/p&gt;
&lt;p&gt;Un LoD superiore a ogni distanza dà un layer di zone vuoto e una riga nel log, non un
errore. Le zone i cui punti sono allineati vengono segnalate, non disegnate.&lt;/p&gt;
&lt;p&gt;Le zone si aprono già con lo stile: negative in blu, positive in rosso, graduate per
area.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Separates the &lt;b&gt;ground&lt;/b&gt; of a bare or vegetated 2.5D slope from everything above it
(trees, bushes, boulders), with no training, by the Simple Morphological Filter (SMRF,
Pingel, Vincent &amp;amp; Mitchell 2013). Use it to take vegetation out before measuring change:
the thesis names vegetation as the main source of false change at San Leo and Ricasoli.&lt;/p&gt;
&lt;ol&gt;
&lt;li&gt;The lowest point of each square cell of side &lt;b&gt;c&lt;/b&gt; makes a raster of minimum heights.&lt;/li&gt;
&lt;li&gt;The raster is opened (erosion then dilation) with discs of radius 1, 2, … cells up to the
&lt;b&gt;largest window W&lt;/b&gt;. A cell whose height drops by more than tan θ × window from one
opening to the next is an object; θ is the &lt;b&gt;steepest slope of the terrain&lt;/b&gt;. An inclined
plane comes out of an opening unchanged, so a steep but smooth slope stays ground.&lt;/li&gt;
&lt;li&gt;The ground cells' lowest points, at their own positions, are interpolated linearly into
the ground surface G.&lt;/li&gt;
&lt;li&gt;A point is ground when |z − G| ≤ &lt;b&gt;h&lt;/b&gt; + s × slope of G (the height threshold widened
on steep ground by the slope scalar s).&lt;/li&gt;
&lt;/ol&gt;
&lt;p&gt;The output is the input with &lt;b&gt;classification&lt;/b&gt; 2 for ground and 1 for the rest, and
&lt;b&gt;height_above_ground&lt;/b&gt; (m). Measured on two classified forest ALS files (bench/bench_vegetation.py)
it agrees with their ground class better than the Cloth Simulation Filter.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Choosing the parameters&lt;/b&gt;: c about the spacing of the ground points (2 m for ALS
under forest; 0.5–1 m for a dense UAV or TLS cloud); W wider than the widest tree crown or
bush; θ the steepest ground slope (45° by default, for steep slopes); h the ground's noise
(0.15 m). Large surveys run tile by tile with a halo of W + 4 c.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Separa il &lt;b&gt;terreno&lt;/b&gt; di un versante 2.5D nudo o vegetato da tutto ciò che gli sta sopra
(alberi, cespugli, massi), senza addestramento, con il Simple Morphological Filter (SMRF,
Pingel, Vincent &amp;amp; Mitchell 2013). Usatelo per togliere la vegetazione prima di misurare il
cambiamento: la tesi indica la vegetazione come la principale fonte di falso cambiamento a San
Leo e a Ricasoli.&lt;/p&gt;
&lt;ol&gt;
&lt;li&gt;Il punto più basso di ogni cella quadrata di lato &lt;b&gt;c&lt;/b&gt; forma un raster di quote minime.&lt;/li&gt;
&lt;li&gt;Il raster viene aperto (erosione poi dilatazione) con dischi di raggio 1, 2, … celle fino
alla &lt;b&gt;finestra massima W&lt;/b&gt;. Una cella la cui quota scende più di tan θ × finestra da
un'apertura alla successiva è un oggetto; θ è la &lt;b&gt;pendenza massima del terreno&lt;/b&gt;. Un piano
inclinato esce immutato da un'apertura, quindi un versante ripido ma regolare resta terreno.&lt;/li&gt;
&lt;li&gt;I punti più bassi delle celle di terreno, nelle loro posizioni, sono interpolati
linearmente nella superficie del terreno G.&lt;/li&gt;
&lt;li&gt;Un punto è terreno quando |z − G| ≤ &lt;b&gt;h&lt;/b&gt; + s × pendenza di G (la soglia di altezza
allargata sul terreno ripido dal fattore di pendenza s).&lt;/li&gt;
&lt;/ol&gt;
&lt;p&gt;L'output è l'input con &lt;b&gt;classification&lt;/b&gt; 2 per il terreno e 1 per il resto, e
&lt;b&gt;height_above_ground&lt;/b&gt; (m). Misurato su due file ALS forestali classificati
(bench/bench_vegetation.py) concorda con la loro classe del terreno meglio del Cloth
Simulation Filter.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Scelta dei parametri&lt;/b&gt;: c circa la spaziatura dei punti di terreno (2 m per ALS sotto
bosco; 0,5–1 m per una nuvola densa UAV o TLS); W più larga della chioma o del cespuglio più
largo; θ la pendenza massima del terreno (45° di default, per versanti ripidi); h il rumore del
terreno (0,15 m). I rilievi grandi sono elaborati a tile con un alone di W + 4 c.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Computes the &lt;b&gt;level of detection&lt;/b&gt; (LoD): the smallest change that is real and not
noise, from areas that you know did not move between the surveys, drawn as polygons
(thesis 4.2; at San Leo the thesis took the standard deviation of the averaged distances on
the stable areas: 0.13 m).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Input&lt;/b&gt;: a Normal Distance output. &lt;b&gt;Field&lt;/b&gt;: the distance attribute to use
(avg_distance by default; distance or any numeric attribute).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Methods&lt;/b&gt;: σ of the stable distances (the thesis); 1.96 σ (95 % confidence); the 95th
percentile of |distance| on the stable areas (robust to a few outliers); or a user value,
for sites without stable ground (Ricasoli, 0.2 m chosen by hand).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Stable areas&lt;/b&gt;: a polygon layer in any CRS (reprojected to the cloud's); use
"Selected features only" to try a subset. Points are selected by the polygons in &lt;i&gt;map
view&lt;/i&gt; (x, y) and count once where polygons overlap. &lt;b&gt;On a vertical cliff&lt;/b&gt; a polygon
drawn in map view selects every point of the face above and below it: draw stable polygons on
gently sloping ground, or as thin polygons along the foot or the top of a face that did not
move, and look at the per-polygon table of the report — a polygon whose mean or σ stands out
is not stable.&lt;/p&gt;
&lt;p&gt;With fewer than 30 stable points the algorithm still runs but warns that the LoD is
unreliable.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Bias&lt;/b&gt;: the mean of the stable distances is reported; a mean far from 0 reveals a
registration offset. With "Subtract the mean" the LoD is computed on the corrected distances,
and the optional output cloud holds the corrected field.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: LOD (a number a model can pass to Cluster Zones), STABLE_POINTS, MEAN, STD,
RMSE; the report (histogram of the stable distances with mean and ±σ lines, statistics per
polygon and overall); optionally a cloud with &lt;i&gt;stable&lt;/i&gt; (1 inside a stable polygon) and
&lt;i&gt;significant&lt;/i&gt; (|field| &amp;gt; LoD: it then qualifies the chosen field, replacing Normal Distance's flag, which qualifies distance against lod95) so that you can
look at what passes the threshold before clustering.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Calcola il &lt;b&gt;livello di rilevabilità&lt;/b&gt; (LoD): la variazione più piccola che è reale e
non rumore, da aree che sapete non essersi mosse tra i rilievi, disegnate come poligoni
(tesi 4.2; a San Leo la tesi ha preso la deviazione standard delle distanze mediate sulle
aree stabili: 0,13 m).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Dato in ingresso&lt;/b&gt;: un output di Distanza normale. &lt;b&gt;Campo&lt;/b&gt;: l'attributo di
distanza da usare (avg_distance per default; distance o qualsiasi attributo numerico).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Metodi&lt;/b&gt;: σ delle distanze stabili (la tesi); 1,96 σ (confidenza 95 %); il 95°
percentile di |distanza| sulle aree stabili (robusto a pochi valori anomali); oppure un valore
dell'utente, per siti senza terreno stabile (Ricasoli, 0,2 m scelti a mano).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Aree stabili&lt;/b&gt;: un layer di poligoni in qualsiasi SR (riproiettato in quello della
nuvola); usate "Solo elementi selezionati" per provarne un sottoinsieme. I punti sono
selezionati dai poligoni &lt;i&gt;in pianta&lt;/i&gt; (x, y) e contano una volta sola dove i poligoni si
sovrappongono. &lt;b&gt;Su una parete verticale&lt;/b&gt; un poligono disegnato in pianta seleziona tutti i
punti della parete sopra e sotto di esso: disegnate i poligoni stabili su terreno poco
inclinato, o come poligoni sottili lungo il piede o il ciglio di una parete che non si è mossa,
e guardate la tabella per poligono del rapporto — un poligono la cui media o σ spicca non è
stabile.&lt;/p&gt;
&lt;p&gt;Con meno di 30 punti stabili l'algoritmo funziona ma avverte che il LoD è poco
affidabile.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Scostamento&lt;/b&gt;: viene riportata la media delle distanze stabili; una media lontana da 0
rivela uno scostamento di registrazione. Con "Sottrai la distanza media stabile" il LoD è
calcolato sulle distanze corrette, e la nuvola facoltativa in uscita contiene il campo
corretto.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Output&lt;/b&gt;: LOD (un numero che un modello può passare a Zone per raggruppamento),
STABLE_POINTS, MEAN, STD, RMSE; il rapporto (istogramma delle distanze stabili con le linee
della media e di ±σ, statistiche per poligono e complessive); facoltativamente una nuvola con
&lt;i&gt;stable&lt;/i&gt; (1 dentro un poligono stabile) e &lt;i&gt;significant&lt;/i&gt; (|campo| &amp;gt; LoD: qualifica
allora il campo scelto, al posto dell'indicatore di Distanza normale, che qualifica distance
rispetto a lod95) per vedere cosa supera la soglia prima del raggruppamento.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;For every point of the cloud, fits a plane by least squares (SVD, thesis eqs. 7–13) to its
neighbours inside an axis-aligned &lt;b&gt;cube of half-side R&lt;/b&gt; centred on it, and writes a point
cloud with the input's dimensions plus:&lt;/p&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;normal_x, normal_y, normal_z&lt;/b&gt;: unit normal of the plane, oriented upward (or towards
the sensor position when asked — use that for overhangs seen from a terrestrial scanner);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;azimuth&lt;/b&gt;: &lt;i&gt;dip direction&lt;/i&gt; of the plane, degrees clockwise from grid north (0–360):
the direction of the horizontal component of the upward normal, i.e. the direction the slope
faces and falls towards. A plane dipping 40° towards the north-east has azimuth 45; a vertical
face looking west has azimuth 270; a horizontal plane has azimuth 0;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;slope&lt;/b&gt;: dip angle, degrees from horizontal (0–90): 0 horizontal, 90 vertical;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;roughness&lt;/b&gt;: standard deviation of the neighbours' distances to the plane (m);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;density&lt;/b&gt;: neighbours per cubic metre of the cube, neighbours / (2R)³;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;neighbours&lt;/b&gt;: the number of points in the cube, the point itself included.&lt;/li&gt;
&lt;/ul&gt;
&lt;p&gt;Points with fewer than &lt;b&gt;N_min&lt;/b&gt; neighbours get no-data (NaN) attributes.&lt;/p&gt;
&lt;p&gt;The thesis' equations 14–15 leave open which vector the angles are taken from; this
plugin follows the geological convention above (dip direction and dip of the plane).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Cliffs&lt;/b&gt;: on faces within 1° of vertical the azimuth is the direction the face looks
towards, taken from the oriented normal. With upward normals, a face that is vertical up to
noise may then look either way (90 or 270 for a north–south face), and a slightly overhanging
face has the dip direction of its plane, opposite to where it looks. For the facing direction of
a rock face (the thesis' NE/SW faces at San Leo), orient the normals &lt;i&gt;towards the sensor
position&lt;/i&gt; (the scanner's x, y, z).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Choosing R&lt;/b&gt;: large enough that the plane is not disturbed by small-scale roughness
(about 10–20 points in the cube at least), small enough to follow the slope's shape. The
thesis used R = 1 m on a TLS rock cliff (San Leo) and 0.5 m on a UAV earth slope (Ricasoli).
For airborne lidar at about 1 point/m² use R ≈ 3 m.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Input&lt;/b&gt;: a point cloud layer, or a LAS/LAZ (1.2–1.4), COPC or ASCII text file
(x y z [more columns], with or without a header) — also in QGIS builds without PDAL.
Coordinates must be in a projected CRS in metres; heights in feet (compound CRS) are converted.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Output&lt;/b&gt;: chosen by extension: &lt;i&gt;.copc.laz&lt;/i&gt; (default; loads in every QGIS), .las,
.laz, or .txt for CloudCompare. The report shows histograms of each attribute and their
statistics.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Per ogni punto della nuvola adatta un piano ai minimi quadrati (SVD, eq. 7–13 della tesi)
ai punti vicini dentro un &lt;b&gt;cubo di semilato R&lt;/b&gt; allineato agli assi e centrato sul punto, e
scrive una nuvola di punti con le dimensioni di quella in ingresso più:&lt;/p&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;normal_x, normal_y, normal_z&lt;/b&gt;: normale unitaria del piano, orientata verso l'alto (o
verso la posizione del sensore se richiesto — da usare per gli strapiombi visti da uno scanner
terrestre);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;azimuth&lt;/b&gt;: &lt;i&gt;direzione di immersione&lt;/i&gt; del piano, in gradi in senso orario dal nord
della griglia (0–360): la direzione della componente orizzontale della normale verso l'alto,
cioè la direzione verso cui il versante è esposto e scende. Un piano che immerge di 40° verso
nord-est ha azimut 45; una parete verticale esposta a ovest ha azimut 270; un piano orizzontale
ha azimut 0;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;slope&lt;/b&gt;: inclinazione, in gradi dall'orizzontale (0–90): 0 orizzontale, 90
verticale;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;roughness&lt;/b&gt;: deviazione standard delle distanze dei vicini dal piano (m);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;density&lt;/b&gt;: vicini per metro cubo del cubo, vicini / (2R)³;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;neighbours&lt;/b&gt;: il numero di punti nel cubo, compreso il punto stesso.&lt;/li&gt;
&lt;/ul&gt;
&lt;p&gt;I punti con meno di &lt;b&gt;N_min&lt;/b&gt; vicini hanno attributi nulli (NaN).&lt;/p&gt;
&lt;p&gt;Le equazioni 14–15 della tesi non dicono da quale vettore si prendono gli angoli; questo
plugin segue la convenzione geologica qui sopra (direzione di immersione e inclinazione del
piano).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Pareti&lt;/b&gt;: sulle facce entro 1° dalla verticale l'azimut è la direzione verso cui la
faccia guarda, presa dalla normale orientata. Con normali verso l'alto, una faccia verticale a
meno del rumore può guardare in un verso o nell'altro (90 o 270 per una faccia nord–sud), e una
faccia leggermente strapiombante ha la direzione di immersione del suo piano, opposta a quella
verso cui guarda. Per l'esposizione di una parete rocciosa (le facce NE/SO di San Leo nella
tesi) orientate le normali &lt;i&gt;verso la posizione del sensore&lt;/i&gt; (x, y, z dello scanner).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Scelta di R&lt;/b&gt;: abbastanza grande perché il piano non sia disturbato dalla rugosità a
piccola scala (almeno 10–20 punti nel cubo), abbastanza piccolo da seguire la forma del
versante. La tesi ha usato R = 1 m su una parete rocciosa rilevata con TLS (San Leo) e 0,5 m su
un versante in terra rilevato da UAV (Ricasoli). Per un lidar aereo a circa 1 punto/m² usate
R ≈ 3 m.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Dato in ingresso&lt;/b&gt;: un layer di nuvola di punti, o un file LAS/LAZ (1.2–1.4), COPC o
testo ASCII (x y z [altre colonne], con o senza intestazione) — anche nelle versioni di QGIS
senza PDAL. Le coordinate devono essere in un SR proiettato in metri; le quote in piedi (SR
composto) vengono convertite.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Output&lt;/b&gt;: scelto dall'estensione: &lt;i&gt;.copc.laz&lt;/i&gt; (default; si apre in ogni QGIS),
.las, .laz, o .txt per CloudCompare. Il rapporto mostra gli istogrammi di ogni attributo e le
loro statistiche.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Measures the change between a &lt;b&gt;reference&lt;/b&gt; and a &lt;b&gt;compared&lt;/b&gt; survey along the
reference's local normals, for every reference point (thesis 4.1.2.2).&lt;/p&gt;
&lt;p&gt;The normal of each reference point is the best-fit plane of its neighbourhood cube of
half-side &lt;b&gt;R&lt;/b&gt; (as in Morphometry; when the reference is a Morphometry output made with the
same R, N_min and orientation, its normals are reused). The compared points inside a
&lt;b&gt;square prism&lt;/b&gt; — base 2r × 2r perpendicular to the normal (sides along the plane's strike
and dip), axis along the normal through the reference point, full length &lt;b&gt;Za&lt;/b&gt; centred on
it, so change up to ±Za/2 is found — are averaged to their barycentre.&lt;/p&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;distance&lt;/b&gt;: signed distance from the reference point to that barycentre along the
normal (m); positive in the normal's direction (upward, or towards the sensor);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;distance_x, distance_y, distance_z&lt;/b&gt;: its components along the map axes;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;avg_distance&lt;/b&gt;: the mean distance of the reference points in a cube of half-side
&lt;b&gt;Ra&lt;/b&gt; (the thesis' noise-reducing average; Ra = 0 switches it off);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;compared_points&lt;/b&gt;, &lt;b&gt;reference_points&lt;/b&gt;: points of each cloud in the prism;
&lt;b&gt;spread_compared&lt;/b&gt;, &lt;b&gt;spread_reference&lt;/b&gt;: their standard deviation along the normal;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;lod95&lt;/b&gt; = 1.96·√(σ₁² + σ₂²/n₂) + registration error (a 95 % bound already, as
Co-registration gives it: added as it is), the 95 % uncertainty of
&lt;b&gt;distance&lt;/b&gt;, and &lt;b&gt;significant&lt;/b&gt; (|distance| &amp;gt; lod95): σ₁, σ₂ are the spreads of the
reference and compared points in the prism, n₂ the compared count. The distance starts at one
reference point, so that point's own scatter σ₁ counts whole. On two white-noise surveys of
unchanged ground (planes of three orientations, 30–400 points per prism, noise 2 mm–5 cm)
significant flags 4.8–5.0 % of the points, as a 95 % test should; on the unchanged ground of
the mountain sample 2.2 % (its reference has no added noise, its spread includes roughness).
&lt;i&gt;significant qualifies distance only.&lt;/i&gt;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;lod95_m3c2&lt;/b&gt; = 1.96·(√(σ₁²/n₁ + σ₂²/n₂) + registration error) and
&lt;b&gt;significant_m3c2&lt;/b&gt; (|distance| &amp;gt; lod95_m3c2): M3C2's threshold (Lague et al. 2013), the
uncertainty of a distance between two means, kept to compare with CloudCompare, PDAL and
py4dgeo. Applied to this distance it raises false alarms: on the same unchanged ground it
flags 61.7–89.1 % of the white-noise points and 38.9 % on the mountain sample. Do not use it to
decide what changed.&lt;/li&gt;
&lt;li&gt;&lt;b&gt;avg_distance&lt;/b&gt; has no flag here: its uncertainty is that of an average of correlated
distances (neighbouring prisms share compared points), smaller than lod95 but not given by
either formula. Take it from stable areas with &lt;b&gt;Level of Detection&lt;/b&gt;, which writes a
&lt;i&gt;significant&lt;/i&gt; flag for the field you choose (distance or avg_distance).&lt;/li&gt;
&lt;/ul&gt;
&lt;p&gt;An empty prism gives no-data (NaN), never 0 — the thesis' grey points.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Sign&lt;/b&gt;: with the first survey as reference, a detachment scar or loss of material is
negative and a bulge, deformation or deposit is positive; with the later survey as reference
the signs are reversed.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Difference from M3C2&lt;/b&gt;: M3C2 measures between the means of the reference and the
compared points in a cylinder; here (as in the thesis) the distance starts at the original
reference point, and the search volume is a square prism, not a cylinder.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Vertical mode&lt;/b&gt; measures along the vertical instead of the local normal (a DEM of
difference without gridding, thesis 6.2): distance = change of height.&lt;/p&gt;
&lt;p&gt;Both clouds must be in the same projected CRS (in metres; heights in feet are converted).
Clouds in different CRSs are refused: reproject one of them first.&lt;/p&gt;
&lt;p&gt;Thesis parameters: San Leo (TLS cliff) R = 1, r = 0.5, Za = 5, Ra = 1 m; Ricasoli (UAV)
R = 0.5, r = 0.5, Za = 5, Ra = 1 m.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Misura la variazione tra un rilievo di &lt;b&gt;riferimento&lt;/b&gt; e uno &lt;b&gt;confrontato&lt;/b&gt; lungo le
normali locali del riferimento, per ogni punto di riferimento (tesi 4.1.2.2).&lt;/p&gt;
&lt;p&gt;La normale di ogni punto di riferimento è il piano che meglio approssima il suo cubo di
vicinato di semilato &lt;b&gt;R&lt;/b&gt; (come in Morfometria; se il riferimento è un output di
Morfometria fatto con gli stessi R, N_min e orientazione, le sue normali vengono riusate). I
punti confrontati dentro un &lt;b&gt;prisma a base quadrata&lt;/b&gt; — base 2r × 2r perpendicolare alla
normale (lati lungo la direzione e l'immersione del piano), asse lungo la normale passante per
il punto di riferimento, lunghezza totale &lt;b&gt;Za&lt;/b&gt; centrata su di esso, così che si rilevano
variazioni fino a ±Za/2 — sono mediati nel loro baricentro.&lt;/p&gt;
&lt;ul&gt;
&lt;li&gt;&lt;b&gt;distance&lt;/b&gt;: distanza con segno dal punto di riferimento a quel baricentro lungo la
normale (m); positiva nel verso della normale (verso l'alto, o verso il sensore);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;distance_x, distance_y, distance_z&lt;/b&gt;: le sue componenti lungo gli assi della
carta;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;avg_distance&lt;/b&gt;: la distanza media dei punti di riferimento in un cubo di semilato
&lt;b&gt;Ra&lt;/b&gt; (la media della tesi che riduce il rumore; Ra = 0 la disattiva);&lt;/li&gt;
&lt;li&gt;&lt;b&gt;compared_points&lt;/b&gt;, &lt;b&gt;reference_points&lt;/b&gt;: i punti di ciascuna nuvola nel prisma;
&lt;b&gt;spread_compared&lt;/b&gt;, &lt;b&gt;spread_reference&lt;/b&gt;: la loro deviazione standard lungo la
normale;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;lod95&lt;/b&gt; = 1,96·√(σ₁² + σ₂²/n₂) + errore di registrazione (già un limite al 95 %,
come lo dà Co-registration: sommato così com'è), l'incertezza al 95 % di
&lt;b&gt;distance&lt;/b&gt;, e &lt;b&gt;significant&lt;/b&gt; (|distance| &amp;gt; lod95): σ₁, σ₂ sono le dispersioni dei
punti di riferimento e confrontati nel prisma, n₂ il numero dei confrontati. La distanza parte
da un solo punto di riferimento, quindi la dispersione σ₁ di quel punto conta per intero. Su
due rilievi con rumore bianco di terreno invariato (piani di tre orientazioni, 30–400 punti per
prisma, rumore da 2 mm a 5 cm) significant segnala il 4,8–5,0 % dei punti, come deve un test al
95 %; sul terreno invariato del campione della montagna il 2,2 % (il suo riferimento non ha
rumore aggiunto, la sua dispersione comprende la rugosità). &lt;i&gt;significant qualifica solo
distance.&lt;/i&gt;&lt;/li&gt;
&lt;li&gt;&lt;b&gt;lod95_m3c2&lt;/b&gt; = 1,96·(√(σ₁²/n₁ + σ₂²/n₂) + errore di registrazione) e
&lt;b&gt;significant_m3c2&lt;/b&gt; (|distance| &amp;gt; lod95_m3c2): la soglia di M3C2 (Lague et al. 2013),
l'incertezza di una distanza tra due medie, tenuta per il confronto con CloudCompare, PDAL e
py4dgeo. Applicata a questa distanza dà falsi allarmi: sullo stesso terreno invariato segnala
il 61,7–89,1 % dei punti con rumore bianco e il 38,9 % sul campione della montagna. Non usatela
per decidere che cosa è cambiato.&lt;/li&gt;
&lt;li&gt;&lt;b&gt;avg_distance&lt;/b&gt; qui non ha indicatore: la sua incertezza è quella di una media di
distanze correlate (prismi vicini condividono punti confrontati), minore di lod95 ma non data
da nessuna delle due formule. Ricavatela dalle aree stabili con &lt;b&gt;Livello di
rilevabilità&lt;/b&gt;, che scrive un indicatore &lt;i&gt;significant&lt;/i&gt; per il campo scelto (distance o
avg_distance).&lt;/li&gt;
&lt;/ul&gt;
&lt;p&gt;Un prisma vuoto dà un valore nullo (NaN), mai 0 — i punti grigi della tesi.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Segno&lt;/b&gt;: con il primo rilievo come riferimento, una nicchia di distacco o una perdita
di materiale è negativa e un rigonfiamento, una deformazione o un deposito è positivo; con il
rilievo successivo come riferimento i segni si invertono.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Differenza da M3C2&lt;/b&gt;: M3C2 misura tra le medie dei punti di riferimento e confrontati
in un cilindro; qui (come nella tesi) la distanza parte dal punto di riferimento originale, e
il volume di ricerca è un prisma a base quadrata, non un cilindro.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Modo verticale&lt;/b&gt;: misura lungo la verticale invece che lungo la normale locale (un DEM
di differenza senza griglia, tesi 6.2): distanza = variazione di quota.&lt;/p&gt;
&lt;p&gt;Le due nuvole devono essere nello stesso SR proiettato (in metri; le quote in piedi vengono
convertite). Nuvole in SR diversi sono rifiutate: riproiettatene prima una.&lt;/p&gt;
&lt;p&gt;Parametri della tesi: San Leo (parete TLS) R = 1, r = 0,5, Za = 5, Ra = 1 m; Ricasoli (UAV)
R = 0,5, r = 0,5, Za = 5, Ra = 1 m.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;Moves the &lt;b&gt;compared&lt;/b&gt; survey onto the &lt;b&gt;reference&lt;/b&gt; by ICP (Iterative Closest
Point) fitted on areas known not to have moved, so that the comparison measures the slope's
change and not a misalignment (thesis 2 and 5.1.2: San Leo's scans were aligned by ICP before
any comparison). Run it before Normal Distance.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Stable areas&lt;/b&gt;: a polygon layer in any CRS; only the compared points inside the
polygons (in map view, x, y) drive the fit, so a scar or a bulge outside them does not bias
it. Without polygons every compared point drives it and, at each step, the 10 % with the
largest residuals are left out (robust to moderate change in the overlap). Fewer than 10
points per unknown (60 for a rigid motion, 30 for a translation) are refused, with the count
per polygon.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Motion&lt;/b&gt;: rigid (rotation and translation, 6 degrees of freedom) or translation only.
&lt;b&gt;Method&lt;/b&gt;: point-to-plane ICP (default: distance of each point to the tangent plane of its
nearest reference point, from the reference's normals of cube half-side R; a Morphometry
output made with the same R is reused) or point-to-point ICP (distance to the nearest
reference point). On sparse airborne lidar (under 1 point/m²) R must hold about 20 points:
a run whose stable points find no reference normal says so and suggests an R from the point
spacing.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;What the stable areas cannot determine&lt;/b&gt;: one planar stable area (a road, a quarry
floor, one rock face) fixes only the motion along its normal and the two tilts; the shifts
within it and the rotation about its normal are free. The fit finds such directions in its
normal equations (an eigenvalue under 0.001 of the largest) and says which in the log and the
report, e.g. "shift within a plane dipping 17° towards azimuth 0°". &lt;b&gt;Directions the stable
areas do not determine&lt;/b&gt;: leave them unmoved, with a warning (default), or refuse the
registration, naming the stable areas to add.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;A motion that does not improve the fit is not applied&lt;/b&gt;: the fitted motion is tested
against its own uncertainty (Wald test, its parameters against their covariance, χ² at 95 %);
below the limit it is what the noise and the resampling of the surveys allow, and the survey
is left where it was (the initial transformation, or unmoved), said in the log and the
report. A survey registered onto itself has no residual and is not moved.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Largest correspondence distance&lt;/b&gt; (m): a compared point farther than this from every
reference point is not paired; it must exceed the misalignment. &lt;b&gt;Convergence&lt;/b&gt; (m): the
fit stops when the last step moved no point more than this; a fit that does not converge in
the largest number of iterations stops with its last RMS, and nothing is written.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Initial transformation&lt;/b&gt;: an optional text file of 4 lines of 4 numbers separated by
spaces (e.g. a coarse alignment saved by CloudCompare; at most 4 KB are read), or its 16
numbers typed row by row as CloudCompare shows them, in the compared cloud's coordinates; it
is applied before the fit and is part of the result. Its first 3 rows and columns must be a
rotation (|RᵀR − I| at most 0.0001, no mirror): a scale or a shear is refused.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Large surveys&lt;/b&gt; (advanced &lt;b&gt;MEMORY_LIMIT&lt;/b&gt;, GB, and &lt;b&gt;DASK_SCHEDULER&lt;/b&gt;): when a
survey needs more than the memory limit, a Dask scheduler is given or the output is a .vpc,
the registration runs tile by tile with the fit of the run in memory: the stable points and
the reference points within their reach (with their normals, fitted with their R halo) are
gathered tile by tile, and the moved cloud (in any output format) is written tile by tile.
When the stable points and the reference around them do not fit the memory limit, the fit is
driven by a regular subset of the stable points, said in the log with the count kept.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: the moved compared cloud, every input dimension kept; TRANSFORM, the 4×4
matrix (moved point = matrix × (x, y, z, 1), in the compared file's units) as 4 lines of 4
numbers separated by spaces, the layout CloudCompare reads with &lt;i&gt;-APPLY_TRANS&lt;/i&gt; and
writes; RMS_BEFORE and RMS_AFTER (m), the RMS of the residuals of the fitted stable points
(distance to the reference's tangent plane, or to the nearest point) before and after;
&lt;b&gt;REGISTRATION_ERROR&lt;/b&gt; (m), to give to Normal Distance's REGISTRATION_ERROR: the 95 %
bound of the error the fitted motion leaves at any point of the compared survey, from the
covariance of the six parameters of the fit (σ² of the residuals times the inverse normal
matrix, residuals correlated within cubes of the correspondence distance counted once) at the
corners of the survey, where the rotations' lever is longest. The report gives the matrix, the
rotation angles and translation, the standard errors of the motion and its test, the
directions left unmoved, histograms of the residuals before and after, a table of the
residuals per stable polygon (a polygon whose mean or σ after the fit stands out has probably moved: leave it out) and the convergence curve.&lt;/p&gt;
</source>
      <translation>&lt;p&gt;Sposta il rilievo &lt;b&gt;confrontato&lt;/b&gt; sul &lt;b&gt;riferimento&lt;/b&gt; con ICP (Iterative Closest
Point) adattato su aree che si sa non essersi mosse, così che il confronto misuri il cambiamento del versante
e non un disallineamento (tesi 2 e 5.1.2: le scansioni di San Leo furono allineate con ICP prima
di ogni confronto). Eseguitelo prima di Normal Distance.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Aree stabili&lt;/b&gt;: uno strato di poligoni in qualsiasi SR; solo i punti confrontati dentro i
poligoni (in pianta, x, y) guidano l'adattamento, così che una nicchia di distacco o un rigonfiamento fuori da essi non lo
falsi. Senza poligoni ogni punto confrontato lo guida e, a ogni passo, il 10 % con i
residui più grandi è escluso (robusto a un cambiamento moderato nella sovrapposizione). Meno di 10
punti per incognita (60 per un moto rigido, 30 per una traslazione) sono rifiutati, con il conteggio
per poligono.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Movimento&lt;/b&gt;: rigido (rotazione e traslazione, 6 gradi di libertà) o solo traslazione.
&lt;b&gt;Metodo&lt;/b&gt;: ICP punto-piano (predefinito: distanza di ogni punto dal piano tangente nel suo
punto di riferimento più vicino, dalle normali del riferimento con semilato del cubo R; un
risultato di Morphometry fatto con lo stesso R viene riusato) o ICP punto-punto (distanza dal
punto di riferimento più vicino). Su lidar aereo rado (meno di 1 punto/m²) R deve contenere
circa 20 punti: un'esecuzione i cui punti stabili non trovano normali del riferimento lo dice e
suggerisce un R dalla spaziatura dei punti.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Ciò che le aree stabili non determinano&lt;/b&gt;: un'unica area stabile piana (una strada, il
piazzale di una cava, una sola parete di roccia) fissa solo il moto lungo la sua normale e le due
inclinazioni; le traslazioni nel suo piano e la rotazione attorno alla sua normale restano libere.
L'adattamento trova queste direzioni nelle sue equazioni normali (un autovalore sotto 0,001 del
più grande) e dice quali nel log e nel rapporto, es. "traslazione entro un piano inclinato di 17°
verso l'azimut 0°". &lt;b&gt;Direzioni del moto che le aree stabili non determinano&lt;/b&gt;: lasciarle
ferme, con un avviso (predefinito), o rifiutare la registrazione, indicando le aree stabili da
aggiungere.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Un moto che non migliora l'adattamento non è applicato&lt;/b&gt;: il moto adattato è messo a
confronto con la sua stessa incertezza (test di Wald, i suoi parametri rispetto alla loro
covarianza, χ² al 95 %); sotto il limite è ciò che il rumore e il ricampionamento dei rilievi
consentono, e il rilievo resta dov'era (la trasformazione iniziale, o fermo), come dicono il log e
il rapporto. Un rilievo registrato su se stesso non ha residui e non viene spostato.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Distanza massima di corrispondenza&lt;/b&gt; (m): un punto confrontato più lontano di così da ogni
punto di riferimento non viene accoppiato; deve superare il disallineamento. &lt;b&gt;Convergenza&lt;/b&gt; (m): l'adattamento
si ferma quando l'ultimo passo non ha spostato alcun punto più di questo valore; un adattamento che non converge entro
il numero massimo di iterazioni si ferma con il suo ultimo RMS, e non si scrive nulla.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Trasformazione iniziale&lt;/b&gt;: un file di testo facoltativo di 4 righe di 4 numeri separati da
spazi (es. un allineamento grossolano salvato da CloudCompare; se ne leggono al massimo 4 KB), o i
suoi 16 numeri digitati riga per riga come li mostra CloudCompare, nelle coordinate della nuvola
confrontata; è applicata prima dell'adattamento e fa parte del risultato. Le sue prime 3 righe e
colonne devono essere una rotazione (|RᵀR − I| al più 0,0001, senza specchiatura): una scala o
una deformazione di taglio è rifiutata.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Rilievi grandi&lt;/b&gt; (parametri avanzati &lt;b&gt;MEMORY_LIMIT&lt;/b&gt;, GB, e &lt;b&gt;DASK_SCHEDULER&lt;/b&gt;): quando un
rilievo richiede più del limite di memoria, è indicato uno scheduler Dask o il risultato è un
.vpc, la registrazione è eseguita a tasselli con l'adattamento dell'esecuzione in memoria: i
punti stabili e i punti del riferimento alla loro portata (con le loro normali, calcolate con il
bordo R) sono raccolti a tasselli, e la nuvola spostata (in qualsiasi formato di uscita) è
scritta a tasselli. Quando i punti stabili e il riferimento attorno a essi non stanno nel limite di
memoria, l'adattamento è guidato da un sottoinsieme regolare dei punti stabili, indicato nel
log con il numero di punti conservati.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Risultati&lt;/b&gt;: la nuvola confrontata spostata, con ogni dimensione conservata; TRANSFORM, la matrice 4×4
(punto spostato = matrice × (x, y, z, 1), nelle unità del file confrontato) come 4 righe di 4
numeri separati da spazi, il formato che CloudCompare legge con &lt;i&gt;-APPLY_TRANS&lt;/i&gt; e
scrive; RMS_BEFORE e RMS_AFTER (m), l'RMS dei residui dei punti stabili adattati
(distanza dal piano tangente del riferimento, o dal punto più vicino) prima e dopo;
&lt;b&gt;REGISTRATION_ERROR&lt;/b&gt; (m), da dare a REGISTRATION_ERROR di Normal Distance: il limite al 95 %
dell'errore che il moto adattato lascia in qualsiasi punto del rilievo confrontato, dalla
covarianza dei sei parametri dell'adattamento (σ² dei residui per l'inversa della matrice normale,
residui correlati entro cubi della distanza di corrispondenza contati una volta) agli angoli del
rilievo, dove il braccio delle rotazioni è più lungo. Il rapporto riporta la matrice, gli angoli
di rotazione e la traslazione, gli errori standard del moto e il suo test, le direzioni lasciate
ferme, gli istogrammi dei residui prima e
dopo, una tabella dei residui per poligono stabile (un poligono la cui media o σ dopo l'adattamento
si distingue si è probabilmente mosso: escludetelo) e la curva di convergenza.&lt;/p&gt;
</translation>
    </message>
    <message>
      <source>&lt;p&gt;The thesis' whole framework on two surveys: Morphometry of the reference, Normal Distance
to the compared survey, the Level of Detection from stable areas (σ of the averaged distances,
or another method, or a user value), and Cluster Zones of the significant change, written as
hazard-map polygons with their areas. The results also give the level of detection, the
number of zones of each sign, their total areas and the registration error used.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Co-register the compared survey on the stable areas first&lt;/b&gt; (off by default): before
measuring, the compared survey is moved onto the reference by Co-registration on Stable
Areas (point-to-plane ICP, rigid motion, fitted only on the points inside the stable-area
polygons, or on the whole overlap without polygons; the reference's normals are the
Morphometry's), and Normal Distance measures the moved survey with the registration's
REGISTRATION_ERROR added to its uncertainty (lod95). The &lt;b&gt;largest correspondence
distance&lt;/b&gt; (m) must exceed the misalignment. The transformation and the Co-registration
report are outputs; the registration error is also among the results (0 without
registration). Off, the model measures the compared survey as it is, with no registration
error. For the other registration settings run Co-registration on Stable Areas first and
give its output as the compared survey.&lt;/p&gt;
&lt;p&gt;In the Model Designer the step hangs on a &lt;i&gt;Conditional branch&lt;/i&gt;, the only branching a
QGIS model has: its branch "register" follows the box, and Co-registration depends on it.
Normal Distance reads the registered survey and the registration error through expressions,
coalesce(@Registration_REGISTERED_PATH, parameter('compared')) and
coalesce(@Registration_REGISTRATION_ERROR, 0), which fall back on the compared survey and 0
when the step was skipped (a step fed directly by a skipped step's outputs would be skipped
too). So one chain of steps serves both cases, from the dialog, the Model Designer and
qgis_process (register=true).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Memory limit&lt;/b&gt; (GB, advanced, default 2): given to every step. Surveys whose points
need more are processed tile by tile, each tile with a halo wide enough that every point gets
the result it has in memory; the steps' clouds are then written as COPC (.copc.laz). A Dask
scheduler for all the steps is set in the provider's settings (Processing options, Slope
Change).&lt;/p&gt;
</source>
      <translation>&lt;p&gt;L'intero metodo della tesi su due rilievi: Morfometria del riferimento, Distanza normale
dal rilievo confrontato, il Livello di rilevabilità dalle aree stabili (σ delle distanze
mediate, o un altro metodo, o un valore dell'utente) e Zone per raggruppamento della
variazione significativa, scritte come poligoni della carta di pericolosità con le loro aree. I
risultati danno anche il livello di rilevabilità, il numero di zone di ogni segno, le loro aree
totali e l'errore di registrazione usato.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Coregistrare prima il rilievo confrontato sulle aree stabili&lt;/b&gt; (disattivato in
partenza): prima della misura, il rilievo confrontato viene spostato sul riferimento con
Coregistrazione sulle aree stabili (ICP punto-piano, moto rigido, adattato soltanto sui punti
interni ai poligoni delle aree stabili, o sull'intera sovrapposizione senza poligoni; le
normali del riferimento sono quelle della Morfometria), e Distanza normale misura il rilievo
spostato aggiungendo alla sua incertezza (lod95) il REGISTRATION_ERROR della registrazione. La
&lt;b&gt;massima distanza di corrispondenza&lt;/b&gt; (m) deve superare il disallineamento. La
trasformazione e il report della Coregistrazione sono output; l'errore di registrazione è anche
tra i risultati (0 senza registrazione). Disattivata, il modello misura il rilievo confrontato
così com'è, senza errore di registrazione. Per le altre impostazioni della registrazione
eseguite prima Coregistrazione sulle aree stabili e date il suo output come rilievo
confrontato.&lt;/p&gt;
&lt;p&gt;Nel Model Designer il passo dipende da un &lt;i&gt;Ramo condizionale&lt;/i&gt;, l'unica diramazione che
un modello QGIS possiede: il suo ramo "register" segue la casella, e la Coregistrazione
dipende da esso. Distanza normale legge il rilievo registrato e l'errore di registrazione con
le espressioni coalesce(@Registration_REGISTERED_PATH, parameter('compared')) e
coalesce(@Registration_REGISTRATION_ERROR, 0), che ripiegano sul rilievo confrontato e su 0
quando il passo è stato saltato (un passo alimentato direttamente dagli output di un passo
saltato sarebbe saltato anch'esso). Così un'unica catena di passi serve entrambi i casi, dalla
finestra di dialogo, dal Model Designer e da qgis_process (register=true).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Limite di memoria&lt;/b&gt; (GB, avanzato, predefinito 2): passato a ogni passo. I rilievi i cui
punti richiedono di più sono elaborati per tasselli, ciascuno con un alone abbastanza ampio
perché ogni punto abbia il risultato che ha in memoria; le nuvole dei passi sono allora scritte
in COPC (.copc.laz). Uno scheduler Dask per tutti i passi si imposta nelle impostazioni del
provider (Opzioni di Processing, Slope Change).&lt;/p&gt;
</translation>
    </message>
  </context>
</TS>
