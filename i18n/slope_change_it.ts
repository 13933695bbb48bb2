<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it">
  <context>
    <name>SlopeChange</name>
    <message>
      <source>Two outputs have the same file name: give each output its own file.</source>
      <translation>Due output hanno lo stesso nome di file: date a ciascun output un file proprio.</translation>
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
      <source>Unexpected error in {} ({}: {}). Check the inputs and parameters; if they look right, please report it with the log of a run with --verbose (in QGIS: the Log Messages panel).</source>
      <translation>Errore inatteso in {} ({}: {}). Controllate i dati e i parametri; se sono corretti, segnalate l'errore allegando il log di un'esecuzione con --verbose (in QGIS: il pannello Messaggi di log).</translation>
    </message>
    <message>
      <source>Coordinate reference system (overrides the one in the file)</source>
      <translation>Sistema di riferimento delle coordinate (sostituisce quello del file)</translation>
    </message>
    <message>
      <source>this computer</source>
      <translation>questo computer</translation>
    </message>
    <message>
      <source>{}: {}. Check that the file or folder exists and that you may write there.</source>
      <translation>{}: {}. Controllate che il file o la cartella esista e che abbiate i permessi di scrittura.</translation>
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
      <source>HTML files (*.html)</source>
      <translation>File HTML (*.html)</translation>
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
      <source>{} tiles with points, {:.1f} m a side; peak memory of this process {:.2f} GB</source>
      <translation>{} tasselli con punti, di {:.1f} m di lato; memoria di picco di questo processo {:.2f} GB</translation>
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
      <source>The output {} would write over the input {}. Choose another file name for {}.</source>
      <translation>L'output {} sovrascriverebbe il dato in ingresso {}. Scegliete un altro nome di file per {}.</translation>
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
      <source>{} report</source>
      <translation>Rapporto {}</translation>
    </message>
    <message>
      <source>{:,} points do not fit the memory limit of {:g} GB, so they are processed tile by tile, and a cloud written tile by tile must be a .copc.laz or a .vpc (virtual point cloud). Choose one of these for {}, or raise MEMORY_LIMIT.</source>
      <translation>{:,} punti non stanno nel limite di memoria di {:g} GB, quindi sono elaborati a tasselli, e una nuvola scritta a tasselli deve essere un .copc.laz o un .vpc (nuvola di punti virtuale). Scegliete uno di questi formati per {}, oppure aumentate MEMORY_LIMIT.</translation>
    </message>
    <message>
      <source>{:,} points: processed tile by tile on {} (memory limit {:g} GB)</source>
      <translation>{:,} punti: elaborati a tasselli su {} (limite di memoria {:g} GB)</translation>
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
      <source>Reading {}</source>
      <translation>Lettura di {}</translation>
    </message>
    <message>
      <source>{:,} points</source>
      <translation>{:,} punti</translation>
    </message>
    <message>
      <source>Writing {}</source>
      <translation>Scrittura di {}</translation>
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
      <source>Reference: {:,} points; compared: {:,} points</source>
      <translation>Riferimento: {:,} punti; confrontata: {:,} punti</translation>
    </message>
    <message>
      <source>Median distance {:.3f} m; {:,} points significant (|distance| &gt; lod95, its 95 % uncertainty: {:.1%}; on unchanged ground under white noise 4.8–5.0 %) and {:,} beyond M3C2's mean-to-mean lod95_m3c2 ({:.1%}; for comparisons only: on the same unchanged ground it flags 61.7–89.1 %)</source>
      <translation>Distanza mediana {:.3f} m; {:,} punti significativi (|distanza| &gt; lod95, la sua incertezza al 95 %: {:.1%}; su terreno invariato con rumore bianco 4,8–5,0 %) e {:,} oltre lod95_m3c2, la soglia media-media di M3C2 ({:.1%}; solo per confronto: sullo stesso terreno invariato ne segnala il 61,7–89,1 %)</translation>
    </message>
    <message>
      <source>No reference point found any compared point in its prism: the clouds {} and {} do not overlap. Check that both clouds are in the same CRS and cover the same area, or lengthen the prism (Za).</source>
      <translation>Nessun punto di riferimento ha trovato punti confrontati nel suo prisma: le nuvole {} e {} non si sovrappongono. Controllate che entrambe le nuvole siano nello stesso SR e coprano la stessa area, oppure allungate il prisma (Za).</translation>
    </message>
    <message>
      <source>{:,} of {:,} reference points found no compared point in their prism: their distance is no-data (a gap, an occlusion, or change beyond ±Za/2).</source>
      <translation>{:,} di {:,} punti di riferimento non hanno trovato punti confrontati nel loro prisma: la loro distanza è nulla (no-data: una lacuna, un'occlusione o una variazione oltre ±Za/2).</translation>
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
      <source>Initial transformation (4×4 text file, e.g. from CloudCompare)</source>
      <translation>Trasformazione iniziale (file di testo 4×4, es. da CloudCompare)</translation>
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
      <source>Distance attribute</source>
      <translation>Attributo della distanza</translation>
    </message>
    <message>
      <source>Text files (*.txt *.mat *.csv);;All files (*)</source>
      <translation>File di testo (*.txt *.mat *.csv);;Tutti i file (*)</translation>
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
periods, matched by overlap of their points), period, dates, days, area_m2, mean_dist,
volume_m3, &lt;b&gt;rate_m_per_day&lt;/b&gt; = mean_dist ÷ days, &lt;b&gt;rate_mm_per_h&lt;/b&gt;, cumulative_dist,
and the change since the zone's previous survey: interval_days, interval_change and
&lt;b&gt;interval_rate_mm_per_h&lt;/b&gt;. Against the reference the period's rate averages everything
since the first survey, so an acceleration shows in the interval rate first; the &lt;b&gt;alert&lt;/b&gt;
level follows it: with rate thresholds (mm/h) each zone and period is "ordinary",
"pre-alarm" (|interval rate| above the pre-alarm rate) or "alarm" (above the alarm rate) — the
Calatabiano early-warning levels (pre-alarm 0.5–1.0 mm/h, alarm above 1.0 mm/h).&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: a folder with each period's Normal Distance cloud (distances_A.copc.laz…),
the zones of every period in one layer (fields period and track_id added), the evolution
table and a report with a line chart of each zone's cumulative displacement over time.&lt;/p&gt;
&lt;p&gt;A survey that does not overlap the reference is named in the error.&lt;/p&gt;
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
days, area_m2, mean_dist, volume_m3, &lt;b&gt;rate_m_per_day&lt;/b&gt; = mean_dist ÷ giorni,
&lt;b&gt;rate_mm_per_h&lt;/b&gt;, cumulative_dist, e la variazione dal rilievo precedente della zona:
interval_days, interval_change e &lt;b&gt;interval_rate_mm_per_h&lt;/b&gt;. Rispetto al riferimento la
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
ISOLATED_POINTS) in the log, the results and the report.&lt;/p&gt;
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
ISOLATED_POINTS) nel registro, nei risultati e nel rapporto.&lt;/p&gt;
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
&lt;li&gt;&lt;b&gt;lod95&lt;/b&gt; = 1.96·(√(σ₁² + σ₂²/n₂) + registration error), the 95 % uncertainty of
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
&lt;li&gt;&lt;b&gt;lod95&lt;/b&gt; = 1,96·(√(σ₁² + σ₂²/n₂) + errore di registrazione), l'incertezza al 95 % di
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
&lt;b&gt;Method&lt;/b&gt;: point-to-plane ICP (default: distance of each point to the reference's local
plane, from the reference's normals of cube half-side R; a Morphometry output made with the
same R is reused) or point-to-point ICP (distance to the nearest reference point).
&lt;b&gt;Largest correspondence distance&lt;/b&gt; (m): a compared point farther than this from every
reference point is not paired; it must exceed the misalignment. &lt;b&gt;Convergence&lt;/b&gt; (m): the
fit stops when the last step moved no point more than this; a fit that does not converge in
the largest number of iterations stops with its last RMS, and nothing is written.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Initial transformation&lt;/b&gt;: an optional text file of 4 lines of 4 numbers separated by
spaces (e.g. a coarse alignment saved by CloudCompare), in the compared cloud's coordinates;
it is applied before the fit and is part of the result.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Outputs&lt;/b&gt;: the moved compared cloud, every input dimension kept; TRANSFORM, the 4×4
matrix (moved point = matrix × (x, y, z, 1), in the compared file's units) as 4 lines of 4
numbers separated by spaces, the layout CloudCompare reads with &lt;i&gt;-APPLY_TRANS&lt;/i&gt; and
writes; RMS_BEFORE and RMS_AFTER (m), the RMS of the residuals of the fitted stable points
(distance to the reference's local plane, or to the nearest point) before and after;
&lt;b&gt;REGISTRATION_ERROR&lt;/b&gt; (m), the uncertainty the alignment leaves in a distance measured
along a normal, to give to Normal Distance's REGISTRATION_ERROR: sqrt(b² + s²/n), with b the
length of the mean residual vector after the fit (an offset the motion could not remove),
s = RMS_AFTER and n the number of cubes, of side the largest correspondence distance, that
hold fitted points (residuals closer together count as one independent measure). The report
gives the matrix, the rotation angles and translation, histograms of the residuals before and
after, a table of the residuals per stable polygon (a polygon whose mean or σ after the fit
stands out has probably moved: leave it out) and the convergence curve.&lt;/p&gt;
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
&lt;b&gt;Metodo&lt;/b&gt;: ICP punto-piano (predefinito: distanza di ogni punto dal piano locale del riferimento,
dalle normali del riferimento con semilato del cubo R; un risultato di Morphometry fatto con lo
stesso R viene riusato) o ICP punto-punto (distanza dal punto di riferimento più vicino).
&lt;b&gt;Distanza massima di corrispondenza&lt;/b&gt; (m): un punto confrontato più lontano di così da ogni
punto di riferimento non viene accoppiato; deve superare il disallineamento. &lt;b&gt;Convergenza&lt;/b&gt; (m): l'adattamento
si ferma quando l'ultimo passo non ha spostato alcun punto più di questo valore; un adattamento che non converge entro
il numero massimo di iterazioni si ferma con il suo ultimo RMS, e non si scrive nulla.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Trasformazione iniziale&lt;/b&gt;: un file di testo facoltativo di 4 righe di 4 numeri separati da
spazi (es. un allineamento grossolano salvato da CloudCompare), nelle coordinate della nuvola confrontata;
è applicata prima dell'adattamento e fa parte del risultato.&lt;/p&gt;
&lt;p&gt;&lt;b&gt;Risultati&lt;/b&gt;: la nuvola confrontata spostata, con ogni dimensione conservata; TRANSFORM, la matrice 4×4
(punto spostato = matrice × (x, y, z, 1), nelle unità del file confrontato) come 4 righe di 4
numeri separati da spazi, il formato che CloudCompare legge con &lt;i&gt;-APPLY_TRANS&lt;/i&gt; e
scrive; RMS_BEFORE e RMS_AFTER (m), l'RMS dei residui dei punti stabili adattati
(distanza dal piano locale del riferimento, o dal punto più vicino) prima e dopo;
&lt;b&gt;REGISTRATION_ERROR&lt;/b&gt; (m), l'incertezza che l'allineamento lascia in una distanza misurata
lungo una normale, da dare a REGISTRATION_ERROR di Normal Distance: sqrt(b² + s²/n), con b la
lunghezza del vettore medio dei residui dopo l'adattamento (uno scostamento che il moto non ha potuto togliere),
s = RMS_AFTER e n il numero di cubi, di lato la distanza massima di corrispondenza, che
contengono punti adattati (residui più vicini contano come una sola misura indipendente). Il rapporto
riporta la matrice, gli angoli di rotazione e la traslazione, gli istogrammi dei residui prima e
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
</translation>
    </message>
  </context>
</TS>
