<?xml version='1.0' encoding='utf-8'?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-05-21T14:02:11"/>
  <contentHeader name="Unnamed" modificationDateTime="2024-05-21T14:47:53"><coordinateInfo><fbd><scaling x="10" y="10"/></fbd><ld><scaling x="10" y="10"/></ld><sfc><scaling x="10" y="10"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes></dataTypes><pous><pou name="program0" pouType="program"><interface><localVars><variable name="setpoint"><type><derived name="HMI_INT"/></type><initialValue><simpleValue value="21"/></initialValue></variable>
<variable name="shown"><type><derived name="HMI_INT"/></type></variable>
<variable name="pressed"><type><derived name="HMI_BOOL"/></type><initialValue><simpleValue value="TRUE"/></initialValue></variable>
<variable name="released"><type><derived name="HMI_BOOL"/></type></variable></localVars></interface>
  <body><FBD>
<inVariable localId="1" height="30" width="50"><position x="10" y="10"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>setpoint</expression></inVariable>
<inVariable localId="2" height="30" width="50"><position x="10" y="20"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>2</expression></inVariable>
<block localId="3" typeName="MUL" height="60" width="60"><position x="100" y="30"/><inputVariables><variable formalParameter="IN1"><connectionPointIn><relPosition x="0" y="30"/><connection refLocalId="1"><position x="100" y="60"/><position x="60" y="60"/></connection></connectionPointIn></variable><variable formalParameter="IN2"><connectionPointIn><relPosition x="0" y="50"/><connection refLocalId="2"><position x="100" y="80"/><position x="60" y="80"/></connection></connectionPointIn></variable></inputVariables><inOutVariables/><outputVariables><variable formalParameter="OUT"><connectionPointOut><relPosition x="60" y="30"/></connectionPointOut></variable></outputVariables></block>
<outVariable localId="4" height="30" width="50"><position x="300" y="40"/><connectionPointIn><relPosition x="0" y="15"/><connection refLocalId="3" formalParameter="OUT"><position x="300" y="55"/><position x="200" y="55"/></connection></connectionPointIn><expression>shown</expression></outVariable>
<inVariable localId="5" height="30" width="50"><position x="10" y="50"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>pressed</expression></inVariable>
<block localId="6" typeName="NOT" height="60" width="60"><position x="100" y="60"/><inputVariables><variable formalParameter="IN"><connectionPointIn><relPosition x="0" y="30"/><connection refLocalId="5"><position x="100" y="90"/><position x="60" y="90"/></connection></connectionPointIn></variable></inputVariables><inOutVariables/><outputVariables><variable formalParameter="OUT"><connectionPointOut><relPosition x="60" y="30"/></connectionPointOut></variable></outputVariables></block>
<outVariable localId="7" height="30" width="50"><position x="300" y="70"/><connectionPointIn><relPosition x="0" y="15"/><connection refLocalId="6" formalParameter="OUT"><position x="300" y="85"/><position x="200" y="85"/></connection></connectionPointIn><expression>released</expression></outVariable>
  </FBD></body></pou></pous></types>
  <instances><configurations><configuration name="config"><resource name="resource1"><task name="task0" priority="0" interval="T#20ms"><pouInstance name="instance0" typeName="program0"/></task></resource></configuration></configurations></instances>
</project>
