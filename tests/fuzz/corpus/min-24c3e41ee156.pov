#version 3.7;
global_settings { assumed_gamma 1 max_trace_level
#ifdef (Q)––––––––†–––––––––––l%obal_set#elseifersion .).7; globa<.­2..5,.25,.6,.6>)} fin––––––––––––n ..7; globa<.­2..5,.25,.6,.6>)} finmergeme-1 pigmo1,0.7> } ~ #} sphere {#v2ersio3~ #}ion 3. global ..7; globa<.­2..5,.25,.6,.6>)y finish{ah#mbieme-2 pig3#version.7;
cnrvetvruersion 8.eent{3.7;
gljecnr*