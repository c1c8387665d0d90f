<?xml version="1.0" ?>
<!-- Played by capture_operator_view.py (paraview test-script) after
     operator_view.py: closes the MRNav Plan dock, which has nothing to show
     in the operator view, so that the views get the window's width. -->
<pqevents>
  <pqevent object="pqClientMainWindow/pqMRNavPlanPanel/qt_dockwidget_closebutton" command="activate" arguments="" />
</pqevents>
