<?xml version='1.0' encoding='utf-8'?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-05-21T14:02:11"/>
  <contentHeader name="Unnamed" modificationDateTime="2024-05-21T14:47:53"><coordinateInfo><fbd><scaling x="10" y="10"/></fbd><ld><scaling x="10" y="10"/></ld><sfc><scaling x="10" y="10"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes></dataTypes><pous><pou name="program0" pouType="program"><interface><localVars><variable name="level"><type><derived name="PUMP_LEVEL"/></type><initialValue><simpleValue value="5"/></initialValue></variable>
<variable name="q"><type><INT/></type></variable></localVars></interface>
  <body><FBD>
<inVariable localId="1" height="30" width="50"><position x="10" y="10"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>level</expression></inVariable>
<inVariable localId="2" height="30" width="50"><position x="10" y="20"/><connectionPointOut><relPosition x="50" y="15"/></connectionPointOut><expression>1</expression></inVariable>
<block localId="3" typeName="ADD" height="60" width="60"><position x="100" y="30"/><inputVariables><variable formalParameter="IN1"><connectionPointIn><relPosition x="0" y="30"/><connection refLocalId="1"><position x="100" y="60"/><position x="60" y="60"/></connection></connectionPointIn></variable><variable formalParameter="IN2"><connectionPointIn><relPosition x="0" y="50"/><connection refLocalId="2"><position x="100" y="80"/><position x="60" y="80"/></connection></connectionPointIn></variable></inputVariables><inOutVariables/><outputVariables><variable formalParameter="OUT"><connectionPointOut><relPosition x="60" y="30"/></connectionPointOut></variable></outputVariables></block>
<outVariable localId="4" height="30" width="50"><position x="300" y="40"/><connectionPointIn><relPosition x="0" y="15"/><connection refLocalId="3" formalParameter="OUT"><position x="300" y="55"/><position x="200" y="55"/></connection></connectionPointIn><expression>q</expression></outVariable>
  </FBD></body></pou></pous></types>
  <instances><configurations><configuration name="config"><resource name="resource1"><task name="task0" priority="0" interval="T#20ms"><pouInstance name="instance0" typeName="program0"/></task></resource></configuration></configurations></instances>
</project>
