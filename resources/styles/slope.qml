<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis version="3.40.6-Bratislava" styleCategories="Symbology">
  <renderer maximumScreenError="0.29999999999999999" horizontalTriangleFilterUnit="MM" horizontalTriangleFilterThreshold="5" type="ramp" min="0" pointSymbol="0" renderAsTriangles="0" horizontalTriangleFilter="0" max="90" pointSize="1.4" drawOrder2d="0" attribute="slope" maximumScreenErrorUnit="MM" pointSizeUnit="MM" pointSizeMapUnitScale="3x:0,0,0,0,0,0">
    <colorrampshader labelPrecision="6" clip="0" classificationMode="2" maximumValue="90" colorRampType="INTERPOLATED" minimumValue="0">
      <colorramp type="gradient" name="[source]">
        <Option type="Map">
          <Option type="QString" name="color1" value="26,152,80,255,rgb:0.10196078431372549,0.59607843137254901,0.31372549019607843,1"/>
          <Option type="QString" name="color2" value="103,0,31,255,rgb:0.40392156862745099,0,0.12156862745098039,1"/>
          <Option type="QString" name="direction" value="ccw"/>
          <Option type="QString" name="discrete" value="0"/>
          <Option type="QString" name="rampType" value="gradient"/>
          <Option type="QString" name="spec" value="rgb"/>
          <Option type="QString" name="stops" value="0.166667;166,217,106,255,rgb:0.65098039215686276,0.85098039215686272,0.41568627450980394,1;rgb;ccw:0.333333;254,224,139,255,rgb:0.99607843137254903,0.8784313725490196,0.54509803921568623,1;rgb;ccw:0.5;252,141,89,255,rgb:0.9882352941176471,0.55294117647058827,0.34901960784313724,1;rgb;ccw:0.666667;215,48,39,255,rgb:0.84313725490196079,0.18823529411764706,0.15294117647058825,1;rgb;ccw"/>
        </Option>
      </colorramp>
      <item alpha="255" color="#1a9850" value="0" label="0°"/>
      <item alpha="255" color="#a6d96a" value="15" label="15°"/>
      <item alpha="255" color="#fee08b" value="30" label="30°"/>
      <item alpha="255" color="#fc8d59" value="45" label="45°"/>
      <item alpha="255" color="#d73027" value="60" label="60°"/>
      <item alpha="255" color="#67001f" value="90" label="90°"/>
      <rampLegendSettings useContinuousLegend="1" suffix="" orientation="2" direction="0" minimumLabel="" prefix="" maximumLabel="">
        <numericFormat id="basic">
          <Option type="Map">
            <Option type="invalid" name="decimal_separator"/>
            <Option type="int" name="decimals" value="6"/>
            <Option type="int" name="rounding_type" value="0"/>
            <Option type="bool" name="show_plus" value="false"/>
            <Option type="bool" name="show_thousand_separator" value="true"/>
            <Option type="bool" name="show_trailing_zeros" value="false"/>
            <Option type="invalid" name="thousand_separator"/>
          </Option>
        </numericFormat>
      </rampLegendSettings>
    </colorrampshader>
  </renderer>
  <blendMode>0</blendMode>
</qgis>
