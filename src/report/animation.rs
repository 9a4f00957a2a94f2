//! Animated mode shapes for `report.html`: every model mode (shaft solid, sleeves dashed,
//! drawn along x) and every measured mode (its points as dots over the paired model shape),
//! swinging as W(x)·sin(ωt) at a viewing rate, with a mode selector and play/pause. Plain
//! inline SVG and JavaScript, no network: the data are a JSON object in the page.

use crate::campaign::{CampaignResult, MeasuredShapes};
use crate::model::ModeShape;
use serde::Serialize;

#[derive(Serialize)]
struct Line {
    name: String,
    dashed: bool,
    /// (x m, W) pairs, W in the entry's units.
    xy: Vec<[f64; 2]>,
}

#[derive(Serialize)]
struct Entry {
    label: String,
    lines: Vec<Line>,
    /// (x m, value, point name).
    dots: Vec<(f64, f64, String)>,
}

fn round(v: f64) -> f64 {
    (v * 1e5).round() / 1e5
}

fn lines_of(s: &ModeShape, scale: f64) -> Vec<Line> {
    let take = |pts: &[crate::model::ShapePoint]| {
        pts.iter()
            .map(|p| [round(p.x_m), round(p.w * scale)])
            .collect()
    };
    let mut v = vec![Line {
        name: "shaft".into(),
        dashed: false,
        xy: take(&s.shaft),
    }];
    for (n, pts) in &s.sleeves {
        v.push(Line {
            name: n.clone(),
            dashed: true,
            xy: take(pts),
        });
    }
    v
}

fn entries(
    model: &[ModeShape],
    measured: Option<&MeasuredShapes>,
    model_of: &[Option<usize>],
) -> Vec<Entry> {
    let mut out = Vec::new();
    if let Some(ms) = measured {
        for (i, m) in ms.modes.iter().enumerate() {
            let Some((k, s)) = model_of
                .get(i)
                .copied()
                .flatten()
                .and_then(|k| model.get(k).map(|s| (k, s)))
            else {
                continue;
            };
            let (scale, values) = super::figures::on_model(m, s, ms);
            out.push(Entry {
                label: format!(
                    "measured mode {}: {:.2} Hz (points) over model mode {}",
                    i + 1,
                    m.frequency_hz,
                    k + 1
                ),
                lines: lines_of(s, scale),
                dots: ms
                    .positions_m
                    .iter()
                    .zip(&values)
                    .zip(&ms.points)
                    .map(|((x, v), p)| (round(*x), round(*v), p.clone()))
                    .collect(),
            });
        }
    }
    for (k, s) in model.iter().enumerate() {
        out.push(Entry {
            label: format!("model mode {}: {:.2} Hz", k + 1, s.frequency_hz),
            lines: lines_of(s, 1.0),
            dots: Vec::new(),
        });
    }
    out
}

const SCRIPT: &str = r#"(function(){
var root=document.getElementById('shape-animation');
var data=JSON.parse(root.querySelector('script[type="application/json"]').textContent);
var svg=root.querySelector('svg'), sel=root.querySelector('select'), btn=root.querySelector('button');
var NS='http://www.w3.org/2000/svg', W=1000, H=340, L=70, R=30, T=30, B=50;
var playing=true, t0=performance.now(), current=0, els=[];
data.forEach(function(e,i){var o=document.createElement('option');o.value=i;o.textContent=e.label;sel.appendChild(o);});
function el(n,a){var x=document.createElementNS(NS,n);for(var k in a)x.setAttribute(k,a[k]);svg.appendChild(x);return x;}
function build(){
  while(svg.lastChild)svg.removeChild(svg.lastChild);els=[];
  var e=data[current], xs=[], m=1e-12;
  e.lines.forEach(function(l){l.xy.forEach(function(p){xs.push(p[0]);m=Math.max(m,Math.abs(p[1]));});});
  e.dots.forEach(function(d){xs.push(d[0]);m=Math.max(m,Math.abs(d[1]));});
  var x0=Math.min.apply(null,xs), x1=Math.max.apply(null,xs), pad=0.03*(x1-x0);x0-=pad;x1+=pad;m*=1.15;
  var sx=function(x){return L+(x-x0)/(x1-x0)*(W-L-R);}, sy=function(w){return T+(1-w/m)*(H-T-B)/2;};
  el('rect',{'class':'plot-area',x:L,y:T,width:W-L-R,height:H-T-B,fill:'none',stroke:'#d0d7de'});
  el('line',{x1:L,x2:W-R,y1:sy(0),y2:sy(0),stroke:'#999','stroke-dasharray':'3 3'});
  var tx=el('text',{x:(L+W-R)/2,y:H-12,'text-anchor':'middle','font-size':13,'font-family':'sans-serif'});tx.textContent='x (m)';
  [x0+pad,(x0+x1)/2,x1-pad].forEach(function(v){var t=el('text',{x:sx(v),y:H-B+18,'text-anchor':'middle','font-size':12,'font-family':'sans-serif'});t.textContent=v.toFixed(2);});
  var colors=['#1f77b4','#d62728','#2ca02c','#9467bd'];
  e.lines.forEach(function(l,i){
    els.push({kind:'line',l:l,node:el('polyline',{fill:'none',stroke:colors[i%4],'stroke-width':2.5,'stroke-dasharray':l.dashed?'7 4':'none'})});
    var k=el('text',{x:L+8+150*i,y:18,'font-size':13,'font-family':'sans-serif',fill:colors[i%4]});k.textContent=(l.dashed?'- - ':'— ')+l.name;
  });
  e.dots.forEach(function(d){
    els.push({kind:'dot',d:d,node:el('circle',{r:6,fill:'#000'}),label:(function(){var t=el('text',{'font-size':12,'font-family':'sans-serif','text-anchor':'middle'});t.textContent=d[2];return t;})()});
  });
  root.sx=sx;root.sy=sy;
}
function frame(now){
  var a=playing?Math.sin(2*Math.PI*(now-t0)/1600):1, sx=root.sx, sy=root.sy;
  els.forEach(function(o){
    if(o.kind==='line'){o.node.setAttribute('points',o.l.xy.map(function(p){return sx(p[0]).toFixed(1)+','+sy(a*p[1]).toFixed(1);}).join(' '));}
    else{var y=sy(a*o.d[1]);o.node.setAttribute('cx',sx(o.d[0]));o.node.setAttribute('cy',y);o.label.setAttribute('x',sx(o.d[0]));o.label.setAttribute('y',y-10);}
  });
  if(playing)requestAnimationFrame(frame);
}
sel.addEventListener('change',function(){current=+sel.value;build();frame(performance.now());});
btn.addEventListener('click',function(){playing=!playing;btn.textContent=playing?'Pause':'Play';if(playing){t0=performance.now();requestAnimationFrame(frame);}else frame(0);});
build();requestAnimationFrame(frame);
})();"#;

/// The animation's HTML block, or `None` without model shapes.
pub fn html(r: &CampaignResult) -> Option<String> {
    let measured = r.modal.as_ref().and_then(|m| m.shapes.as_ref().ok());
    let model_of = super::campaign_modal::model_of(r, measured.map_or(0, |s| s.modes.len()));
    let e = entries(&r.model.shapes, measured, &model_of);
    if e.is_empty() {
        return None;
    }
    // `</` cannot end the script early: JSON escapes it.
    let json = serde_json::to_string(&e).ok()?.replace("</", "<\\/");
    Some(format!(
        "<div class=\"animation\" id=\"shape-animation\"><div class=\"controls\"><label>Mode <select aria-label=\"mode\"></select></label><button type=\"button\">Pause</button><span>W(x)·sin(ωt), slowed to 1.6 s a cycle; measured points as dots (units as in the measured-shapes figure)</span></div><svg viewBox=\"0 0 1000 340\" role=\"img\" aria-label=\"animated mode shape\"></svg><script type=\"application/json\">{json}</script><script>{SCRIPT}</script></div>"
    ))
}
