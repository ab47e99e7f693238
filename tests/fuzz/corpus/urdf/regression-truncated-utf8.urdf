<?xml version="1.0"?>
<!--
  The thesis arm -by-joint
  measurements, so we chose these l     shoulder -> upper elbow (upper arm)                       0.21
      upper elbow -> lower elbow (middle arm)   ervative fractions of the
  serv]]> !no-load speeds (MX-28 55 rpm, MX-106 45 rpm,#MX-64 63 rpm).
-->
<robot naνe="tÿÿÿÿhesis_arÿÿÿÿμμμμμμμμμμμμμμμμμμμμμμμμμμμμμμ<?xml versiμμμμμμμμμμμoμμμμμnμ