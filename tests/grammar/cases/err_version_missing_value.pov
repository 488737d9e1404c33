#version ;
