<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0200">
  <fileHeader companyName="" productName="CODESYS" productVersion="CODESYS V3.5 SP14 Patch 3" creationDateTime="2024-06-12T09:05:51.2260418" />
  <contentHeader name="ScalingCFC.project" modificationDateTime="2024-06-12T09:04:13.6402275">
    <coordinateInfo>
      <fbd>
        <scaling x="1" y="1" />
      </fbd>
      <ld>
        <scaling x="1" y="1" />
      </ld>
      <sfc>
        <scaling x="1" y="1" />
      </sfc>
    </coordinateInfo>
    <addData>
      <data name="http://www.3s-software.com/plcopenxml/projectinformation" handleUnknown="implementation">
        <ProjectInformation />
      </data>
    </addData>
  </contentHeader>
  <types>
    <dataTypes />
    <pous>
      <pou name="PLC_PRG" pouType="program">
        <interface>
          <inputVars>
            <variable name="raw">
              <type>
                <INT />
              </type>
            </variable>
          </inputVars>
          <outputVars>
            <variable name="level">
              <type>
                <REAL />
              </type>
            </variable>
            <variable name="delta">
              <type>
                <REAL />
              </type>
            </variable>
            <variable name="root">
              <type>
                <REAL />
              </type>
            </variable>
            <variable name="root_i">
              <type>
                <INT />
              </type>
            </variable>
          </outputVars>
          <localVars>
            <variable name="gain">
              <type>
                <REAL />
              </type>
              <initialValue>
                <simpleValue value="0.5" />
              </initialValue>
            </variable>
            <variable name="prev_level">
              <type>
                <REAL />
              </type>
            </variable>
          </localVars>
        </interface>
        <body>
          <ST>
            <xhtml xmlns="http://www.w3.org/1999/xhtml" />
          </ST>
          <addData>
            <data name="http://www.3s-software.com/plcopenxml/cfc" handleUnknown="implementation">
              <CFC>
                <inVariable localId="1">
                  <position x="2" y="4" />
                  <connectionPointOut>
                    <expression />
                  </connectionPointOut>
                  <expression>raw</expression>
                </inVariable>
                <connector localId="22" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="1" formalParameter="raw" />
                  </connectionPointIn>
                </connector>
                <block localId="2" executionOrderId="0" typeName="INT_TO_REAL">
                  <position x="8" y="4" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="22" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <inVariable localId="3">
                  <position x="12" y="7" />
                  <connectionPointOut>
                    <expression />
                  </connectionPointOut>
                  <expression>gain</expression>
                </inVariable>
                <connector localId="23" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="2" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <connector localId="24" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="3" formalParameter="gain" />
                  </connectionPointIn>
                </connector>
                <block localId="4" executionOrderId="1" typeName="MUL">
                  <position x="18" y="4" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="23" />
                      </connectionPointIn>
                    </variable>
                    <variable formalParameter="In2">
                      <connectionPointIn>
                        <relPosition x="0" y="1" />
                        <connection refLocalId="24" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <inVariable localId="5">
                  <position x="22" y="7" />
                  <connectionPointOut>
                    <expression />
                  </connectionPointOut>
                  <expression>4.0</expression>
                </inVariable>
                <connector localId="25" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="4" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <connector localId="26" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="5" formalParameter="4.0" />
                  </connectionPointIn>
                </connector>
                <block localId="6" executionOrderId="2" typeName="DIV">
                  <position x="27" y="4" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="25" />
                      </connectionPointIn>
                    </variable>
                    <variable formalParameter="In2">
                      <connectionPointIn>
                        <relPosition x="0" y="1" />
                        <connection refLocalId="26" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <connector localId="27" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="14" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <outVariable localId="7" executionOrderId="9">
                  <position x="64" y="10" />
                  <connectionPointIn>
                    <relPosition x="0" y="0" />
                    <connection refLocalId="27" />
                  </connectionPointIn>
                  <expression>prev_level</expression>
                </outVariable>
                <connector localId="28" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="9" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <block localId="8" executionOrderId="11" typeName="SQRT">
                  <position x="25" y="16" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="28" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <connector localId="29" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="2" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <block localId="9" executionOrderId="10" typeName="ABS">
                  <position x="18" y="16" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="29" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <inVariable localId="10">
                  <position x="31" y="7" />
                  <connectionPointOut>
                    <expression />
                  </connectionPointOut>
                  <expression>0.0</expression>
                </inVariable>
                <connector localId="30" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="6" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <connector localId="31" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="10" formalParameter="0.0" />
                  </connectionPointIn>
                </connector>
                <block localId="11" executionOrderId="3" typeName="MAX">
                  <position x="36" y="4" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="30" />
                      </connectionPointIn>
                    </variable>
                    <variable formalParameter="In2">
                      <connectionPointIn>
                        <relPosition x="0" y="1" />
                        <connection refLocalId="31" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <inVariable localId="12">
                  <position x="40" y="7" />
                  <connectionPointOut>
                    <expression />
                  </connectionPointOut>
                  <expression>100.0</expression>
                </inVariable>
                <connector localId="32" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="11" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <connector localId="33" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="12" formalParameter="100.0" />
                  </connectionPointIn>
                </connector>
                <block localId="13" executionOrderId="4" typeName="MIN">
                  <position x="45" y="4" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="32" />
                      </connectionPointIn>
                    </variable>
                    <variable formalParameter="In2">
                      <connectionPointIn>
                        <relPosition x="0" y="1" />
                        <connection refLocalId="33" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <connector localId="34" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="13" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <block localId="14" executionOrderId="5" typeName="MOVE">
                  <position x="52" y="4" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="34" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <connector localId="35" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="14" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <outVariable localId="15" executionOrderId="6">
                  <position x="64" y="4" />
                  <connectionPointIn>
                    <relPosition x="0" y="0" />
                    <connection refLocalId="35" />
                  </connectionPointIn>
                  <expression>level</expression>
                </outVariable>
                <inVariable localId="16">
                  <position x="52" y="8" />
                  <connectionPointOut>
                    <expression />
                  </connectionPointOut>
                  <expression>prev_level</expression>
                </inVariable>
                <connector localId="36" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="14" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <connector localId="37" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="16" formalParameter="prev_level" />
                  </connectionPointIn>
                </connector>
                <block localId="17" executionOrderId="7" typeName="SUB">
                  <position x="57" y="7" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="36" />
                      </connectionPointIn>
                    </variable>
                    <variable formalParameter="In2">
                      <connectionPointIn>
                        <relPosition x="0" y="1" />
                        <connection refLocalId="37" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <connector localId="38" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="17" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <outVariable localId="18" executionOrderId="8">
                  <position x="64" y="7" />
                  <connectionPointIn>
                    <relPosition x="0" y="0" />
                    <connection refLocalId="38" />
                  </connectionPointIn>
                  <expression>delta</expression>
                </outVariable>
                <connector localId="39" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="8" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <outVariable localId="19" executionOrderId="12">
                  <position x="33" y="16" />
                  <connectionPointIn>
                    <relPosition x="0" y="0" />
                    <connection refLocalId="39" />
                  </connectionPointIn>
                  <expression>root</expression>
                </outVariable>
                <connector localId="40" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="8" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <block localId="20" executionOrderId="13" typeName="REAL_TO_INT">
                  <position x="33" y="19" />
                  <inputVariables>
                    <variable formalParameter="In1">
                      <connectionPointIn>
                        <relPosition x="0" y="0" />
                        <connection refLocalId="40" />
                      </connectionPointIn>
                    </variable>
                  </inputVariables>
                  <inOutVariables />
                  <outputVariables>
                    <variable formalParameter="">
                      <connectionPointOut>
                        <relPosition x="0" y="0" />
                        <expression />
                      </connectionPointOut>
                    </variable>
                  </outputVariables>
                  <addData>
                    <data name="http://www.3s-software.com/plcopenxml/cfccalltype" handleUnknown="implementation">
                      <CallType xmlns="">operator</CallType>
                    </data>
                  </addData>
                </block>
                <connector localId="41" name="">
                  <position x="0" y="0" />
                  <connectionPointIn>
                    <connection refLocalId="20" formalParameter="" />
                  </connectionPointIn>
                </connector>
                <outVariable localId="21" executionOrderId="14">
                  <position x="42" y="19" />
                  <connectionPointIn>
                    <relPosition x="0" y="0" />
                    <connection refLocalId="41" />
                  </connectionPointIn>
                  <expression>root_i</expression>
                </outVariable>
              </CFC>
            </data>
          </addData>
        </body>
        <addData>
          <data name="http://www.3s-software.com/plcopenxml/objectid" handleUnknown="discard">
            <ObjectId>b8e41d06-71c2-4f55-a0de-93c6f2157a4e</ObjectId>
          </data>
        </addData>
      </pou>
    </pous>
  </types>
  <instances>
    <configurations />
  </instances>
  <addData>
    <data name="http://www.3s-software.com/plcopenxml/projectstructure" handleUnknown="discard">
      <ProjectStructure>
        <Object Name="PLC_PRG" ObjectId="b8e41d06-71c2-4f55-a0de-93c6f2157a4e" />
      </ProjectStructure>
    </data>
  </addData>
</project>
