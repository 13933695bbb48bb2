<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis version="3.40.6-Bratislava" styleCategories="Symbology">
  <renderer horizontalTriangleFilterThreshold="5" pointSize="1.39999999999999991" type="classified" maximumScreenError="0.29999999999999999" renderAsTriangles="0" pointSymbol="0" pointSizeMapUnitScale="3x:0,0,0,0,0,0" maximumScreenErrorUnit="MM" attribute="Classification" drawOrder2d="0" horizontalTriangleFilter="0" pointSizeUnit="MM" horizontalTriangleFilterUnit="MM">
    <categories>
      <category pointSize="0" value="1" label="1 other (not ground)" render="true" color="158,158,158,255,rgb:0.61960784313725492,0.61960784313725492,0.61960784313725492,1"/>
      <category pointSize="0" value="2" label="2 ground or rock" render="true" color="166,97,26,255,rgb:0.65098039215686276,0.38039215686274508,0.10196078431372549,1"/>
      <category pointSize="0" value="3" label="3 low vegetation" render="true" color="184,225,134,255,rgb:0.72156862745098038,0.88235294117647056,0.52549019607843139,1"/>
      <category pointSize="0" value="4" label="4 medium vegetation" render="true" color="77,172,38,255,rgb:0.30196078431372547,0.67450980392156867,0.14901960784313725,1"/>
      <category pointSize="0" value="5" label="5 high vegetation" render="true" color="27,120,55,255,rgb:0.10588235294117647,0.47058823529411764,0.21568627450980393,1"/>
    </categories>
  </renderer>
  <blendMode>0</blendMode>
</qgis>
