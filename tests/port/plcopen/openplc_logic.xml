<?xml version='1.0' encoding='utf-8'?>
<project xmlns:ns1="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-05-21T14:02:11"/>
  <contentHeader name="Unnamed" modificationDateTime="2024-05-21T14:47:53">
    <coordinateInfo>
      <fbd>
        <scaling x="10" y="10"/>
      </fbd>
      <ld>
        <scaling x="10" y="10"/>
      </ld>
      <sfc>
        <scaling x="10" y="10"/>
      </sfc>
    </coordinateInfo>
  </contentHeader>
  <types>
    <dataTypes/>
    <pous>
      <pou name="program0" pouType="program">
        <interface>
          <localVars>
            <variable name="a" address="%IX0.0">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="b" address="%IX0.1">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="c" address="%IX0.2">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="n" address="%IW0">
              <type>
                <INT/>
              </type>
            </variable>
            <variable name="out_and" address="%QX0.0">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="out_or" address="%QX0.1">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="latch" address="%QX0.2">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="pulse" address="%QX0.3">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="delayed" address="%QX0.4">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="n_gt" address="%QX0.5">
              <type>
                <BOOL/>
              </type>
            </variable>
            <variable name="n_eq" address="%QX0.6">
              <type>
                <BOOL/>
              </type>
            </variable>
          </localVars>
          <localVars>
            <variable name="sel_out">
              <type>
                <REAL/>
              </type>
            </variable>
            <variable name="lo">
              <type>
                <REAL/>
              </type>
              <initialValue>
                <simpleValue value="1.5"/>
              </initialValue>
            </variable>
            <variable name="hi">
              <type>
                <REAL/>
              </type>
              <initialValue>
                <simpleValue value="-2.25"/>
              </initialValue>
            </variable>
          </localVars>
          <localVars>
            <variable name="RS0">
              <type>
                <derived name="RS"/>
              </type>
            </variable>
            <variable name="R_TRIG0">
              <type>
                <derived name="R_TRIG"/>
              </type>
            </variable>
            <variable name="TON0">
              <type>
                <derived name="TON"/>
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <FBD>
            <inVariable localId="2" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="105"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>a</expression>
            </inVariable>
            <inVariable localId="3" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="145"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>b</expression>
            </inVariable>
            <block localId="1" typeName="AND" executionOrderId="0" height="60" width="70">
              <position x="170" y="90"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="2">
                      <position x="170" y="120"/>
                      <position x="90" y="120"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2" negated="true">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="3">
                      <position x="170" y="140"/>
                      <position x="130" y="140"/>
                      <position x="130" y="160"/>
                      <position x="90" y="160"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="70" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <outVariable localId="4" executionOrderId="0" height="30" width="70" negated="false">
              <position x="300" y="105"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="1" formalParameter="OUT">
                  <position x="300" y="120"/>
                  <position x="240" y="120"/>
                </connection>
              </connectionPointIn>
              <expression>out_and</expression>
            </outVariable>
            <block localId="5" typeName="OR" executionOrderId="0" height="60" width="70">
              <position x="170" y="190"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="6">
                      <position x="170" y="220"/>
                      <position x="90" y="220"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="7">
                      <position x="170" y="240"/>
                      <position x="130" y="240"/>
                      <position x="130" y="260"/>
                      <position x="90" y="260"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="70" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="6" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="205"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>b</expression>
            </inVariable>
            <inVariable localId="7" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="245"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>c</expression>
            </inVariable>
            <outVariable localId="8" executionOrderId="0" height="30" width="70" negated="false">
              <position x="300" y="205"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="5" formalParameter="OUT">
                  <position x="300" y="220"/>
                  <position x="240" y="220"/>
                </connection>
              </connectionPointIn>
              <expression>out_or</expression>
            </outVariable>
            <block localId="9" typeName="RS" instanceName="RS0" executionOrderId="0" height="60" width="50">
              <position x="170" y="290"/>
              <inputVariables>
                <variable formalParameter="S">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="10">
                      <position x="170" y="320"/>
                      <position x="90" y="320"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="R1">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="11">
                      <position x="170" y="340"/>
                      <position x="130" y="340"/>
                      <position x="130" y="360"/>
                      <position x="90" y="360"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="Q1">
                  <connectionPointOut>
                    <relPosition x="50" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="10" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="305"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>c</expression>
            </inVariable>
            <inVariable localId="11" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="345"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>b</expression>
            </inVariable>
            <outVariable localId="12" executionOrderId="0" height="30" width="60" negated="false">
              <position x="300" y="305"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="9" formalParameter="Q1">
                  <position x="300" y="320"/>
                  <position x="220" y="320"/>
                </connection>
              </connectionPointIn>
              <expression>latch</expression>
            </outVariable>
            <block localId="13" typeName="R_TRIG" instanceName="R_TRIG0" executionOrderId="0" height="40" width="60">
              <position x="170" y="390"/>
              <inputVariables>
                <variable formalParameter="CLK">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="14">
                      <position x="170" y="420"/>
                      <position x="90" y="420"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="Q">
                  <connectionPointOut>
                    <relPosition x="60" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="14" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="405"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>a</expression>
            </inVariable>
            <outVariable localId="15" executionOrderId="0" height="30" width="60" negated="false">
              <position x="300" y="405"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="13" formalParameter="Q">
                  <position x="300" y="420"/>
                  <position x="230" y="420"/>
                </connection>
              </connectionPointIn>
              <expression>pulse</expression>
            </outVariable>
            <block localId="16" typeName="TON" instanceName="TON0" executionOrderId="0" height="60" width="50">
              <position x="170" y="470"/>
              <inputVariables>
                <variable formalParameter="IN">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="17">
                      <position x="170" y="500"/>
                      <position x="90" y="500"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="PT">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="18">
                      <position x="170" y="520"/>
                      <position x="140" y="520"/>
                      <position x="140" y="540"/>
                      <position x="110" y="540"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="Q">
                  <connectionPointOut>
                    <relPosition x="50" y="30"/>
                  </connectionPointOut>
                </variable>
                <variable formalParameter="ET">
                  <connectionPointOut>
                    <relPosition x="50" y="50"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="17" executionOrderId="0" height="30" width="30" negated="false">
              <position x="60" y="485"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>a</expression>
            </inVariable>
            <inVariable localId="18" executionOrderId="0" height="30" width="70" negated="false">
              <position x="40" y="525"/>
              <connectionPointOut>
                <relPosition x="70" y="15"/>
              </connectionPointOut>
              <expression>T#50ms</expression>
            </inVariable>
            <outVariable localId="19" executionOrderId="0" height="30" width="70" negated="false">
              <position x="300" y="485"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="16" formalParameter="Q">
                  <position x="300" y="500"/>
                  <position x="220" y="500"/>
                </connection>
              </connectionPointIn>
              <expression>delayed</expression>
            </outVariable>
            <block localId="20" typeName="GT" executionOrderId="0" height="60" width="70">
              <position x="570" y="90"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="21">
                      <position x="570" y="120"/>
                      <position x="490" y="120"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="22">
                      <position x="570" y="140"/>
                      <position x="540" y="140"/>
                      <position x="540" y="160"/>
                      <position x="510" y="160"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="70" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="21" executionOrderId="0" height="30" width="30" negated="false">
              <position x="460" y="105"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>n</expression>
            </inVariable>
            <inVariable localId="22" executionOrderId="0" height="30" width="70" negated="false">
              <position x="440" y="145"/>
              <connectionPointOut>
                <relPosition x="70" y="15"/>
              </connectionPointOut>
              <expression>2#1010</expression>
            </inVariable>
            <outVariable localId="23" executionOrderId="0" height="30" width="60" negated="false">
              <position x="700" y="105"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="20" formalParameter="OUT">
                  <position x="700" y="120"/>
                  <position x="640" y="120"/>
                </connection>
              </connectionPointIn>
              <expression>n_gt</expression>
            </outVariable>
            <block localId="24" typeName="EQ" executionOrderId="0" height="60" width="70">
              <position x="570" y="190"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="25">
                      <position x="570" y="220"/>
                      <position x="490" y="220"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="26">
                      <position x="570" y="240"/>
                      <position x="540" y="240"/>
                      <position x="540" y="260"/>
                      <position x="510" y="260"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="70" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="25" executionOrderId="0" height="30" width="30" negated="false">
              <position x="460" y="205"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>n</expression>
            </inVariable>
            <inVariable localId="26" executionOrderId="0" height="30" width="60" negated="false">
              <position x="450" y="245"/>
              <connectionPointOut>
                <relPosition x="60" y="15"/>
              </connectionPointOut>
              <expression>16#FF</expression>
            </inVariable>
            <outVariable localId="27" executionOrderId="0" height="30" width="60" negated="false">
              <position x="700" y="205"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="24" formalParameter="OUT">
                  <position x="700" y="220"/>
                  <position x="640" y="220"/>
                </connection>
              </connectionPointIn>
              <expression>n_eq</expression>
            </outVariable>
            <block localId="28" typeName="SEL" executionOrderId="0" height="80" width="70">
              <position x="570" y="290"/>
              <inputVariables>
                <variable formalParameter="G">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="29">
                      <position x="570" y="320"/>
                      <position x="490" y="320"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN0">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="30">
                      <position x="570" y="340"/>
                      <position x="490" y="340"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="70"/>
                    <connection refLocalId="31">
                      <position x="570" y="360"/>
                      <position x="490" y="360"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="70" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="29" executionOrderId="0" height="30" width="30" negated="false">
              <position x="460" y="305"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>a</expression>
            </inVariable>
            <inVariable localId="30" executionOrderId="0" height="30" width="30" negated="false">
              <position x="460" y="325"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>lo</expression>
            </inVariable>
            <inVariable localId="31" executionOrderId="0" height="30" width="30" negated="false">
              <position x="460" y="345"/>
              <connectionPointOut>
                <relPosition x="30" y="15"/>
              </connectionPointOut>
              <expression>hi</expression>
            </inVariable>
            <outVariable localId="32" executionOrderId="0" height="30" width="70" negated="false">
              <position x="700" y="305"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="28" formalParameter="OUT">
                  <position x="700" y="320"/>
                  <position x="640" y="320"/>
                </connection>
              </connectionPointIn>
              <expression>sel_out</expression>
            </outVariable>
          </FBD>
        </body>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations>
      <configuration name="Config0">
        <resource name="Res0">
          <task name="task0" priority="0" interval="T#5ms">
            <pouInstance name="instance0" typeName="program0"/>
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
</project>
