<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis version="3.40.6-Bratislava" styleCategories="Symbology">
  <renderer maximumScreenError="0.29999999999999999" horizontalTriangleFilterUnit="MM" horizontalTriangleFilterThreshold="5" type="ramp" min="-1" pointSymbol="0" renderAsTriangles="0" horizontalTriangleFilter="0" max="1" pointSize="1.4" drawOrder2d="0" attribute="avg_distance" maximumScreenErrorUnit="MM" pointSizeUnit="MM" pointSizeMapUnitScale="3x:0,0,0,0,0,0">
    <colorrampshader labelPrecision="6" clip="0" classificationMode="2" maximumValue="1" colorRampType="INTERPOLATED" minimumValue="-1">
      <colorramp type="gradient" name="[source]">
        <Option type="Map">
          <Option type="QString" name="color1" value="44,63,191,255,rgb:0.17254901960784313,0.24705882352941178,0.74901960784313726,1"/>
          <Option type="QString" name="color2" value="215,25,28,255,rgb:0.84313725490196079,0.09803921568627451,0.10980392156862745,1"/>
          <Option type="QString" name="direction" value="ccw"/>
          <Option type="QString" name="discrete" value="0"/>
          <Option type="QString" name="rampType" value="gradient"/>
          <Option type="QString" name="spec" value="rgb"/>
          <Option type="QString" name="stops" value="0.25;63,168,224,255,rgb:0.24705882352941178,0.6588235294117647,0.8784313725490196,1;rgb;ccw:0.5;44,160,44,255,rgb:0.17254901960784313,0.62745098039215685,0.17254901960784313,1;rgb;ccw:0.75;240,192,32,255,rgb:0.94117647058823528,0.75294117647058822,0.12549019607843137,1;rgb;ccw"/>
        </Option>
      </colorramp>
      <item alpha="255" color="#2c3fbf" value="-1" label="−1 m (detachment)"/>
      <item alpha="255" color="#3fa8e0" value="-0.5" label="−0.5 m"/>
      <item alpha="255" color="#2ca02c" value="0" label="0 m"/>
      <item alpha="255" color="#f0c020" value="0.5" label="+0.5 m"/>
      <item alpha="255" color="#d7191c" value="1" label="+1 m (deformation)"/>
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
