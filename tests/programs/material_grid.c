/* material_grid: twelve spheres in three rows and four columns. Rows: no
   ambient, grey ambient, coloured ambient reflection. Columns: diffuse only,
   diffuse + low-shininess specular, diffuse + high-shininess specular,
   diffuse + emission. One white light, a global ambient term. */
#include <GL/glut.h>

static void init(void)
{
    GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position[] = {0.0f, 3.0f, 2.0f, 0.0f};
    GLfloat model_ambient[] = {0.4f, 0.4f, 0.4f, 1.0f};
    GLfloat local_view[] = {0.0f};

    glClearColor(0.0f, 0.1f, 0.1f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void sphereAt(GLfloat x, GLfloat y, const GLfloat *amb, const GLfloat *spec, GLfloat shine,
                     const GLfloat *emit)
{
    GLfloat diffuse[] = {0.1f, 0.5f, 0.8f, 1.0f};
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, shine);
    glMaterialfv(GL_FRONT, GL_EMISSION, emit);
    glutSolidSphere(1.0, 16, 16);
    glPopMatrix();
}

static void display(void)
{
    GLfloat none[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat grey[] = {0.7f, 0.7f, 0.7f, 1.0f};
    GLfloat coloured[] = {0.8f, 0.8f, 0.2f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat glow[] = {0.3f, 0.2f, 0.2f, 0.0f};
    const GLfloat *rowAmbient[3] = {none, grey, coloured};
    int row;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (row = 0; row < 3; ++row) {
        GLfloat y = 3.0f - 3.0f * (GLfloat)row;
        sphereAt(-3.75f, y, rowAmbient[row], none, 0.0f, none);
        sphereAt(-1.25f, y, rowAmbient[row], white, 5.0f, none);
        sphereAt(1.25f, y, rowAmbient[row], white, 100.0f, none);
        sphereAt(3.75f, y, rowAmbient[row], none, 0.0f, glow);
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= (h * 2))
        glOrtho(-6.0, 6.0, -3.0 * ((GLfloat)h * 2) / (GLfloat)w, 3.0 * ((GLfloat)h * 2) / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-6.0 * (GLfloat)w / ((GLfloat)h * 2), 6.0 * (GLfloat)w / ((GLfloat)h * 2), -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("material_grid");
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
