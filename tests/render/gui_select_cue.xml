<?xml version="1.0" ?>
<!-- Played by the GUI test (paraview -test-script) after gui_setup_phantom.py:
     chooses the second cue of the MRNav Plan panel, which highlights its
     stretch of the path in the render view. -->
<pqevents>
  <pqevent object="pqClientMainWindow/pqMRNavPlanPanel/Pages/Plan/Cues" command="setCurrent" arguments="1.0" />
</pqevents>
