<?xml version='1.0' encoding='utf-8'?>
<project xmlns:ns1="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-12-01T08:00:00"/>
  <contentHeader name="Unknown FB" modificationDateTime="2024-12-01T08:30:00">
    <coordinateInfo>
      <fbd>
        <scaling x="8" y="8"/>
      </fbd>
      <ld>
        <scaling x="0" y="0"/>
      </ld>
      <sfc>
        <scaling x="0" y="0"/>
      </sfc>
    </coordinateInfo>
  </contentHeader>
  <types>
    <dataTypes/>
    <pous>
      <pou name="program0" pouType="program">
        <interface>
          <inputVars>
            <variable name="pv">
              <type>
                <REAL/>
              </type>
            </variable>
            <variable name="sp">
              <type>
                <REAL/>
              </type>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="y">
              <type>
                <REAL/>
              </type>
            </variable>
          </outputVars>
          <localVars>
            <variable name="pid0">
              <type>
                <derived name="PID_FIXCYCLE"/>
              </type>
              <addData>
                <data name="http://www.3s-software.com/plcopenxml/attributes" handleUnknown="implementation">
                  <Attributes>
                    <Attribute Name="monitoring" Value="call"/>
                  </Attributes>
                </data>
              </addData>
            </variable>
            <variable name="offset">
              <type>
                <REAL/>
              </type>
              <initialValue>
                <simpleValue value="1.0"/>
              </initialValue>
            </variable>
          </localVars>
        </interface>
        <body>
          <FBD>
            <inVariable localId="1" executionOrderId="0" height="30" width="48" negated="false">
              <position x="40" y="95"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>pv</expression>
            </inVariable>
            <inVariable localId="2" executionOrderId="0" height="30" width="48" negated="false">
              <position x="40" y="135"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>sp</expression>
            </inVariable>
            <inVariable localId="3" executionOrderId="0" height="30" width="48" negated="false">
              <position x="40" y="175"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>2.0</expression>
            </inVariable>
            <inVariable localId="4" executionOrderId="0" height="30" width="48" negated="false">
              <position x="40" y="215"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>10.0</expression>
            </inVariable>
            <inVariable localId="5" executionOrderId="0" height="30" width="48" negated="false">
              <position x="40" y="255"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>0.01</expression>
            </inVariable>
            <block localId="6" typeName="PID_FIXCYCLE" instanceName="pid0" executionOrderId="0" height="120" width="112">
              <position x="160" y="80"/>
              <inputVariables>
                <variable formalParameter="ACTUAL">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="1">
                      <position x="160" y="110"/>
                      <position x="88" y="110"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="SET_POINT">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="2">
                      <position x="160" y="130"/>
                      <position x="124" y="130"/>
                      <position x="124" y="150"/>
                      <position x="88" y="150"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="KP">
                  <connectionPointIn>
                    <relPosition x="0" y="70"/>
                    <connection refLocalId="3">
                      <position x="160" y="150"/>
                      <position x="124" y="150"/>
                      <position x="124" y="190"/>
                      <position x="88" y="190"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="TN">
                  <connectionPointIn>
                    <relPosition x="0" y="90"/>
                    <connection refLocalId="4">
                      <position x="160" y="170"/>
                      <position x="124" y="170"/>
                      <position x="124" y="230"/>
                      <position x="88" y="230"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="CYCLE">
                  <connectionPointIn>
                    <relPosition x="0" y="110"/>
                    <connection refLocalId="5">
                      <position x="160" y="190"/>
                      <position x="124" y="190"/>
                      <position x="124" y="270"/>
                      <position x="88" y="270"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="Y">
                  <connectionPointOut>
                    <relPosition x="112" y="30"/>
                  </connectionPointOut>
                </variable>
                <variable formalParameter="LIMITS_ACTIVE">
                  <connectionPointOut>
                    <relPosition x="112" y="50"/>
                  </connectionPointOut>
                </variable>
                <variable formalParameter="OVERFLOW">
                  <connectionPointOut>
                    <relPosition x="112" y="70"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="7" executionOrderId="0" height="30" width="56" negated="false">
              <position x="320" y="155"/>
              <connectionPointOut>
                <relPosition x="56" y="15"/>
              </connectionPointOut>
              <expression>offset</expression>
            </inVariable>
            <block localId="8" typeName="ADD" executionOrderId="0" height="60" width="64">
              <position x="416" y="80"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="6" formalParameter="Y">
                      <position x="416" y="110"/>
                      <position x="272" y="110"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="7">
                      <position x="416" y="130"/>
                      <position x="396" y="130"/>
                      <position x="396" y="170"/>
                      <position x="376" y="170"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="OUT">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <outVariable localId="9" executionOrderId="0" height="30" width="32" negated="false">
              <position x="528" y="95"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="8" formalParameter="OUT">
                  <position x="528" y="110"/>
                  <position x="480" y="110"/>
                </connection>
              </connectionPointIn>
              <expression>y</expression>
            </outVariable>
          </FBD>
        </body>
        <addData>
          <data name="http://www.example.com/plc/pragmas" handleUnknown="implementation">
            <pragma xmlns="" scope="pou">{optimize 'speed'}</pragma>
          </data>
        </addData>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations>
      <configuration name="config">
        <resource name="resource1">
          <task name="task0" priority="0" interval="T#10ms">
            <pouInstance name="instance0" typeName="program0"/>
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
  <addData>
    <data name="http://www.example.com/plc/layout" handleUnknown="discard">
      <viewport xmlns="" zoom="1.25" x="0" y="0"/>
    </data>
  </addData>
</project>
