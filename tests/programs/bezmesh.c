/* bezmesh: the same kind of bicubic Bezier patch, now lit and filled: the
   evaluator produces the vertices, GL_AUTO_NORMAL the normals, and
   glMapGrid2f + glEvalMesh2 the mesh. 'm' cycles GL_FILL -> GL_LINE ->
   GL_POINT, 'g' changes the grid resolution, 'x' / 'y' turn it. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat ctrl[4][4][3];
static GLenum meshMode = GL_FILL;
static int grid = 20;
static GLfloat rotX = -60.0f, rotZ = 20.0f;

/* ctrl[v][u]: x follows u (stride 3), y follows v (stride 12), so the
   automatic normal dS/du x dS/dv points up (+z) on the front face */
static void makeControlPoints(void)
{
    int u, v;
    for (v = 0; v < 4; v++) {
        for (u = 0; u < 4; u++) {
            ctrl[v][u][0] = 1.2f * ((GLfloat)u - 1.5f);
            ctrl[v][u][1] = 1.2f * ((GLfloat)v - 1.5f);
            /* a hill, lower along one side */
            ctrl[v][u][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 1.5f : -0.5f;
        }
    }
    ctrl[0][0][2] = ctrl[0][1][2] = -1.5f;
    ctrl[3][3][2] = 1.0f;
}

static void init(void)
{
    GLfloat ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };
    GLfloat position[] = { 0.5f, 1.0f, 2.0f, 0.0f };
    GLfloat diffuse[] = { 0.6f, 0.6f, 0.9f, 1.0f };
    GLfloat backDiffuse[] = { 0.9f, 0.5f, 0.3f, 1.0f };
    GLfloat specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };

    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    /* two-sided: the underside gets its own colour. glEvalMesh2 sends each
       quad strip as (u, v), (u, v + dv), (u + du, v), ... which is clockwise
       when u runs along x and v along y, so the front face is the CW one */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glFrontFace(GL_CW);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_BACK, GL_DIFFUSE, backDiffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0f);

    makeControlPoints();
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rotX, 1.0f, 0.0f, 0.0f);
    glRotatef(rotZ, 0.0f, 0.0f, 1.0f);
    glPointSize(2.0f);
    glMapGrid2f(grid, 0.0f, 1.0f, grid, 0.0f, 1.0f);
    glEvalMesh2(meshMode, 0, grid, 0, grid);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-3.0, 3.0, -3.0 * h / w, 3.0 * h / w, -10.0, 10.0);
    else
        glOrtho(-3.0 * w / h, 3.0 * w / h, -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'm': meshMode = meshMode == GL_FILL ? GL_LINE : meshMode == GL_LINE ? GL_POINT : GL_FILL; break;
    case 'g': grid = grid == 20 ? 8 : 20; break;
    case 'x': rotX -= 60.0f; break;
    case 'y': rotZ += 45.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(280, 280);
    glutCreateWindow("bezmesh");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
