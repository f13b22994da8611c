<?xml version='1.0' encoding='utf-8'?>
<project xmlns:ns1="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-09-17T16:40:02"/>
  <contentHeader name="Lag cascade" modificationDateTime="2024-09-18T08:21:45">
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
      <pou name="main" pouType="program">
        <interface>
          <inputVars>
            <variable name="u_in">
              <type>
                <REAL/>
              </type>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="y1">
              <type>
                <REAL/>
              </type>
            </variable>
            <variable name="y2">
              <type>
                <REAL/>
              </type>
            </variable>
          </outputVars>
          <localVars>
            <variable name="lag1">
              <type>
                <derived name="Lag"/>
              </type>
            </variable>
            <variable name="lag2">
              <type>
                <derived name="Lag"/>
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <FBD>
            <block localId="5" typeName="Lag" instanceName="lag2" executionOrderId="0" height="60" width="64">
              <position x="424" y="168"/>
              <inputVariables>
                <variable formalParameter="x">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="6">
                      <position x="424" y="198"/>
                      <position x="328" y="198"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="k">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="7">
                      <position x="424" y="218"/>
                      <position x="400" y="218"/>
                      <position x="400" y="238"/>
                      <position x="376" y="238"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="y">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <continuation name="c1" localId="6" height="30" width="48">
              <position x="280" y="183"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
            </continuation>
            <inVariable localId="7" executionOrderId="0" height="30" width="40" negated="false">
              <position x="336" y="223"/>
              <connectionPointOut>
                <relPosition x="40" y="15"/>
              </connectionPointOut>
              <expression>0.25</expression>
            </inVariable>
            <outVariable localId="8" executionOrderId="0" height="30" width="32" negated="false">
              <position x="560" y="183"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="5" formalParameter="y">
                  <position x="560" y="198"/>
                  <position x="488" y="198"/>
                </connection>
              </connectionPointIn>
              <expression>y2</expression>
            </outVariable>
            <block localId="1" typeName="Lag" instanceName="lag1" executionOrderId="0" height="60" width="64">
              <position x="168" y="40"/>
              <inputVariables>
                <variable formalParameter="x">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="2">
                      <position x="168" y="70"/>
                      <position x="104" y="70"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="k">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="3">
                      <position x="168" y="90"/>
                      <position x="136" y="90"/>
                      <position x="136" y="110"/>
                      <position x="104" y="110"/>
                    </connection>
                  </connectionPointIn>
                </variable>
              </inputVariables>
              <inOutVariables/>
              <outputVariables>
                <variable formalParameter="y">
                  <connectionPointOut>
                    <relPosition x="64" y="30"/>
                  </connectionPointOut>
                </variable>
              </outputVariables>
            </block>
            <inVariable localId="2" executionOrderId="0" height="30" width="48" negated="false">
              <position x="56" y="55"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>u_in</expression>
            </inVariable>
            <inVariable localId="3" executionOrderId="0" height="30" width="40" negated="false">
              <position x="64" y="95"/>
              <connectionPointOut>
                <relPosition x="40" y="15"/>
              </connectionPointOut>
              <expression>0.5</expression>
            </inVariable>
            <connector name="c1" localId="4" height="30" width="48">
              <position x="296" y="55"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="1" formalParameter="y">
                  <position x="296" y="70"/>
                  <position x="232" y="70"/>
                </connection>
              </connectionPointIn>
            </connector>
            <continuation name="c1" localId="9" height="30" width="48">
              <position x="280" y="263"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
            </continuation>
            <outVariable localId="10" executionOrderId="0" height="30" width="32" negated="false">
              <position x="560" y="263"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="9">
                  <position x="560" y="278"/>
                  <position x="328" y="278"/>
                </connection>
              </connectionPointIn>
              <expression>y1</expression>
            </outVariable>
          </FBD>
        </body>
      </pou>
      <pou name="Lag" pouType="functionBlock">
        <interface>
          <inputVars>
            <variable name="x">
              <type>
                <REAL/>
              </type>
            </variable>
            <variable name="k">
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
            <variable name="state">
              <type>
                <REAL/>
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <FBD>
            <inVariable localId="1" executionOrderId="0" height="30" width="32" negated="false">
              <position x="40" y="55"/>
              <connectionPointOut>
                <relPosition x="32" y="15"/>
              </connectionPointOut>
              <expression>x</expression>
            </inVariable>
            <inVariable localId="2" executionOrderId="0" height="30" width="48" negated="false">
              <position x="24" y="95"/>
              <connectionPointOut>
                <relPosition x="48" y="15"/>
              </connectionPointOut>
              <expression>state</expression>
            </inVariable>
            <block localId="3" typeName="SUB" executionOrderId="0" height="60" width="64">
              <position x="120" y="40"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="1">
                      <position x="120" y="70"/>
                      <position x="72" y="70"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="2">
                      <position x="120" y="90"/>
                      <position x="96" y="90"/>
                      <position x="96" y="110"/>
                      <position x="72" y="110"/>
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
            <inVariable localId="4" executionOrderId="0" height="30" width="32" negated="false">
              <position x="136" y="135"/>
              <connectionPointOut>
                <relPosition x="32" y="15"/>
              </connectionPointOut>
              <expression>k</expression>
            </inVariable>
            <block localId="5" typeName="MUL" executionOrderId="0" height="60" width="64">
              <position x="232" y="120"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="4">
                      <position x="232" y="150"/>
                      <position x="168" y="150"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="3" formalParameter="OUT">
                      <position x="232" y="170"/>
                      <position x="208" y="170"/>
                      <position x="208" y="70"/>
                      <position x="184" y="70"/>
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
            <block localId="6" typeName="ADD" executionOrderId="0" height="60" width="64">
              <position x="360" y="80"/>
              <inputVariables>
                <variable formalParameter="IN1">
                  <connectionPointIn>
                    <relPosition x="0" y="30"/>
                    <connection refLocalId="2">
                      <position x="360" y="110"/>
                      <position x="72" y="110"/>
                    </connection>
                  </connectionPointIn>
                </variable>
                <variable formalParameter="IN2">
                  <connectionPointIn>
                    <relPosition x="0" y="50"/>
                    <connection refLocalId="5" formalParameter="OUT">
                      <position x="360" y="130"/>
                      <position x="328" y="130"/>
                      <position x="328" y="150"/>
                      <position x="296" y="150"/>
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
            <outVariable localId="7" executionOrderId="0" height="30" width="32" negated="false">
              <position x="480" y="95"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="6" formalParameter="OUT">
                  <position x="480" y="110"/>
                  <position x="424" y="110"/>
                </connection>
              </connectionPointIn>
              <expression>y</expression>
            </outVariable>
            <outVariable localId="8" executionOrderId="0" height="30" width="48" negated="false">
              <position x="480" y="175"/>
              <connectionPointIn>
                <relPosition x="0" y="15"/>
                <connection refLocalId="6" formalParameter="OUT">
                  <position x="480" y="190"/>
                  <position x="452" y="190"/>
                  <position x="452" y="110"/>
                  <position x="424" y="110"/>
                </connection>
              </connectionPointIn>
              <expression>state</expression>
            </outVariable>
          </FBD>
        </body>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations>
      <configuration name="config">
        <resource name="resource1">
          <task name="task0" priority="0" interval="T#20ms">
            <pouInstance name="instance0" typeName="main"/>
          </task>
        </resource>
      </configuration>
    </configurations>
  </instances>
</project>
