// What the viewer's page uses of three.js: bundled by bundle.sh into three.bundle.js, which
// defines the global THREE. Only these are kept (esbuild drops the rest of the library).
export {
  AmbientLight, AxesHelper, BufferAttribute, BufferGeometry, Color, DirectionalLight, DoubleSide,
  EdgesGeometry, Float32BufferAttribute, GridHelper, Group, Line, LineBasicMaterial,
  LineDashedMaterial, LineSegments, Matrix4, Mesh, MeshBasicMaterial, MeshLambertMaterial,
  PerspectiveCamera, Scene, SphereGeometry, Sprite, SpriteMaterial, CanvasTexture, Vector3,
  WebGLRenderer, Box3, Sphere, OctahedronGeometry, BoxGeometry,
} from "three";
export { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
