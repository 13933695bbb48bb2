<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis version="3.40.6-Bratislava" styleCategories="Symbology">
  <renderer maximumScreenError="0.29999999999999999" horizontalTriangleFilterUnit="MM" horizontalTriangleFilterThreshold="5" type="ramp" min="0" pointSymbol="0" renderAsTriangles="0" horizontalTriangleFilter="0" max="360" pointSize="1.4" drawOrder2d="0" attribute="azimuth" maximumScreenErrorUnit="MM" pointSizeUnit="MM" pointSizeMapUnitScale="3x:0,0,0,0,0,0">
    <colorrampshader labelPrecision="6" clip="0" classificationMode="2" maximumValue="360" colorRampType="INTERPOLATED" minimumValue="0">
      <colorramp type="gradient" name="[source]">
        <Option type="Map">
          <Option type="QString" name="color1" value="215,25,28,255,rgb:0.84313725490196079,0.09803921568627451,0.10980392156862745,1"/>
          <Option type="QString" name="color2" value="215,25,28,255,rgb:0.84313725490196079,0.09803921568627451,0.10980392156862745,1"/>
          <Option type="QString" name="direction" value="ccw"/>
          <Option type="QString" name="discrete" value="0"/>
          <Option type="QString" name="rampType" value="gradient"/>
          <Option type="QString" name="spec" value="rgb"/>
          <Option type="QString" name="stops" value="0.25;240,192,32,255,rgb:0.94117647058823528,0.75294117647058822,0.12549019607843137,1;rgb;ccw:0.5;44,123,182,255,rgb:0.17254901960784313,0.4823529411764706,0.71372549019607845,1;rgb;ccw:0.75;44,160,44,255,rgb:0.17254901960784313,0.62745098039215685,0.17254901960784313,1;rgb;ccw"/>
        </Option>
      </colorramp>
      <item alpha="255" color="#d7191c" value="0" label="0° N"/>
      <item alpha="255" color="#f0c020" value="90" label="90° E"/>
      <item alpha="255" color="#2c7bb6" value="180" label="180° S"/>
      <item alpha="255" color="#2ca02c" value="270" label="270° W"/>
      <item alpha="255" color="#d7191c" value="360" label="360° N"/>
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
